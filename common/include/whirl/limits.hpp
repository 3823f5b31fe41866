// The largest amounts of work Whirl accepts from a command line or a model file, stated once. Beyond them a run
// would take days or more memory than a workstation has (a 20000 x 20000 stability map grows to 8 GB in 30 s),
// so it is refused before any work with a whirl::InputError naming the option or key (exit 2).
#pragma once

#include <cstddef>
#include <string>

namespace whirl::limits {

// Airspeeds of one run: --v lists, --v-range A:B:N, --vd-range, flutter.n_speeds, a study's n_speeds.
inline constexpr std::size_t kMaxSpeeds = 10001;
// Rotational speeds of one `whirl modes --omega` list (Campbell data).
inline constexpr std::size_t kMaxRotorSpeeds = 10001;
// Points along one axis of a stability map (`whirl map --grid`), and on the whole grid (each one a tracked
// flutter solve; 1e6 of them take hours).
inline constexpr std::size_t kMaxMapAxisPoints = 10001;
inline constexpr std::size_t kMaxMapPoints = 1000000;
// Output samples of one time-domain run: `whirl simulate` (t-end / dt) and each pulse run of an identification
// (samples per width x record widths; the thesis' pulse has 402 x 50 = 20100).
inline constexpr std::size_t kMaxTimeSamples = 1000000;

// Throws whirl::InputError(file, line, key, "...: at most LIMIT (what)", n) when n > limit; `what` names the
// counted thing ("airspeeds", "grid points").
void checkCount(double n, std::size_t limit, const std::string& what, const std::string& file, int line, const std::string& key);

}  // namespace whirl::limits

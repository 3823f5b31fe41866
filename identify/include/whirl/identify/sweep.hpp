// Sweeps (issue 4): many configurations (trims x blade variants x scales), each over its speeds, identified
// in parallel over the points (configuration, speed), resumable.
//
// Output folder DIR:
//   DIR/<name>.h5                     the TM file of each configuration (written when all its points are done)
//   DIR/points/<name>/V<v>.h5         one single-speed TM file per point, written atomically when it finishes;
//                                     its `inputs` attribute is the point's key (ConfigSpec::pointInputs)
//   DIR/manifest.json                 what is done: per configuration its inputs hash and per point the file
//                                     and status, rewritten atomically after every point
// A point is reused when its file reads back valid (checksum) and its key matches; anything else (missing,
// truncated, other inputs) is recomputed. Leftover temporary files of a killed run are removed. Points do not
// depend on the order or thread they are computed in, so the TM files are bit-identical for the same inputs.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "whirl/identify/tm_set.hpp"

namespace whirl::identify {

struct SweepProgress {
    std::size_t done = 0, total = 0, reused = 0;  // points
    double elapsed_s = 0, eta_s = 0;              // ETA from the computed points' mean time and the jobs
    std::string what;                             // the point just finished, e.g. "windmill_modal_k1 V = 142 m/s"
    bool computed = false;                        // false: reused from the folder
};

struct SweepOptions {
    std::string out_dir;
    int jobs = 0;  // points in parallel (0 = all cores)
    std::function<void(const SweepProgress&)> progress;  // called after every point (serialised)
};

struct SweepCaseResult {
    std::string name, tm_file;
    std::size_t computed = 0, reused = 0;
};

std::vector<SweepCaseResult> runSweep(const std::vector<ConfigSpec>& cases, const SweepOptions& opt);

}  // namespace whirl::identify

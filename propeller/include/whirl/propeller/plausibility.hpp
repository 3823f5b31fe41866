// Plausibility of a propeller's inputs: warnings, not errors (a propeller may lie outside on purpose), for inputs
// that are valid numbers but almost certainly in the wrong unit (omega in rpm, radii in mm). The user sees them in
// the log; the outputs record them: TM files in their `operations` ("input warning: ..."; `whirl flutter` repeats
// them among its input warnings), the JSON of `whirl trim` and `whirl identify` under "warnings".
// The thresholds, each with its reason, are these and nowhere else.
#pragma once

#include <string>
#include <vector>

#include "whirl/propeller/description.hpp"

namespace whirl::propeller {

struct PlausibilityLimits {
    // Speed of sound of the tip Mach number: sea level, ISA (the model files give no temperature or speed of sound;
    // the thesis' sea-level conditions, §3.1.3).
    static constexpr double kSpeedOfSound_m_s = 340.3;
    // Helical tip Mach number sqrt(V^2 + (Omega R)^2) / a: above 1 the tip is supersonic, far outside the
    // incompressible strip theory of the model (thesis §3.1.1: constant lift slope, no compressibility); the reference
    // propeller reaches 0.85 at 1.4 V_D, and its Omega typed in rpm (1607 as rad/s) gives 5.9.
    static constexpr double kMaxTipMach = 1.0;
    // Tip radius (m): aircraft propellers span some 0.1 to 3 m in radius (the largest turboprops, ~2.8 m); a radius
    // outside 0.05 .. 10 m is a blade given in other units than the SI of the model files (mm as m: 1000 times).
    static constexpr double kMinTipRadius_m = 0.05;
    static constexpr double kMaxTipRadius_m = 10.0;
};

// sqrt(V^2 + (Omega R)^2) / kSpeedOfSound_m_s at flight speed v (m/s), R the tip radius.
double helicalTipMach(const PropellerDefinition& p, double v_m_s);

// The warnings for the propeller flown at the speeds v_m_s (empty: none), each naming the model file, the key and
// the limit: the tip radius outside [kMinTipRadius_m, kMaxTipRadius_m], the helical tip Mach number at the highest
// speed above kMaxTipMach.
std::vector<std::string> plausibilityWarnings(const PropellerDefinition& p, const std::vector<double>& v_m_s);

}  // namespace whirl::propeller

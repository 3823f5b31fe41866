#include "whirl/propeller/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace whirl::propeller {

double helicalTipMach(const PropellerDefinition& p, double v_m_s) {
    return std::hypot(v_m_s, p.omega * p.tipRadius()) / PlausibilityLimits::kSpeedOfSound_m_s;
}

std::vector<std::string> plausibilityWarnings(const PropellerDefinition& p, const std::vector<double>& v_m_s) {
    using L = PlausibilityLimits;
    std::vector<std::string> out;
    const std::string file = p.source.empty() ? std::string("the propeller model") : p.source;
    const double R = p.blade.stations.empty() ? 0.0 : p.tipRadius();
    if (!p.blade.stations.empty() && (R < L::kMinTipRadius_m || R > L::kMaxTipRadius_m))
        out.push_back(fmt::format("{}{}: key 'blade.stations[{}].r': the tip radius {:g} m lies outside the plausible {:g} .. {:g} m "
                                  "of a propeller: are the radii in mm? (model files are in SI units: m)",
                                  file, p.blade.stations.back().line > 0 ? fmt::format(":{}", p.blade.stations.back().line) : "",
                                  p.blade.stations.size() - 1, R, L::kMinTipRadius_m, L::kMaxTipRadius_m));
    if (!v_m_s.empty() && R > 0) {
        const double v = *std::max_element(v_m_s.begin(), v_m_s.end()), M = helicalTipMach(p, v);
        if (M > L::kMaxTipMach)
            out.push_back(fmt::format("{}: key 'propeller.omega': the helical tip Mach number is {:.3g} at V = {:g} m/s (Omega R = "
                                      "{:.4g} m/s, speed of sound {:g} m/s) > {:g}: a supersonic tip, outside the incompressible "
                                      "strip theory; is omega = {:g} rad/s in rpm? (rad/s = rpm * pi / 30)",
                                      file, M, v, p.omega * R, L::kSpeedOfSound_m_s, L::kMaxTipMach, p.omega));
    }
    return out;
}

}  // namespace whirl::propeller

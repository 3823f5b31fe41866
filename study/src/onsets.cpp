// Flutter onsets of a study's analyses (whirl/study/onsets.hpp).
#include "whirl/study/onsets.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace whirl::study {

ModeOnset modeOnset(const Analysis& a, int mode) {
    ModeOnset o;
    if (mode > 0)
        for (const auto& m : a.json["modes"])
            if (m["mode"].get<int>() == mode) o.name = m["name"].get<std::string>();
    for (const auto& fp : a.json["flutter_points"]) {
        if (!fp["onset"].get<bool>() || (mode > 0 && fp["mode"].get<int>() != mode)) continue;
        const double v = fp["v_m_s"].get<double>();
        if (std::isfinite(o.v_f) && v >= o.v_f) continue;
        o.v_f = v;
        o.f_f = fp["f_hz"].get<double>();
        o.below = fp["below_range"].get<bool>();
        o.divergence = fp["divergence"].get<bool>();
        o.extrapolated = fp["extrapolated"].get<bool>();
        o.whirl = fp.contains("whirl") ? fp["whirl"].get<std::string>() : "";
        if (mode == 0) o.name = fp["name"].get<std::string>();
    }
    return o;
}

void firstOnset(Analysis& a) {
    const ModeOnset o = modeOnset(a, 0);
    a.v_f = o.v_f;
    a.f_f = o.f_f;
    a.mode = o.name + (o.whirl.empty() ? "" : " (" + o.whirl + ")");
    a.below = o.below;
    a.divergence = o.divergence;
    a.extrapolated = o.extrapolated;
    a.converged = a.json["converged"].get<bool>();
    a.critical_ok = a.json["convergence"]["critical_ok"].get<bool>();
}

std::string vfText(const Analysis& a) {
    if (!std::isfinite(a.v_f)) return a.critical_ok ? "stable" : "stable (NOT CONVERGED)";
    return fmt::format("{}{:.2f}{}{}{}", a.below ? "<= " : "", a.v_f, a.divergence ? " (divergence)" : "",
                       a.extrapolated ? " (extrapolated TM)" : "", a.critical_ok ? "" : " (NOT CONVERGED)");
}

std::string fmtV(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : "stable"; }
std::string fmtVU(double v) { return std::isfinite(v) ? fmt::format("{:.2f} m/s", v) : "stable"; }

const Analysis* findAnalysis(const std::vector<Analysis>& an, const std::string& name) {
    for (const auto& a : an)
        if (a.name == name) return &a;
    return nullptr;
}

bool thesisStudy(const Study& st, const std::vector<Analysis>& an) {
    return st.thesis_hr || !st.thesis_hr_modes.empty() ||
           std::any_of(an.begin(), an.end(), [](const Analysis& a) { return a.thesis || !a.thesis_modes.empty(); });
}

}  // namespace whirl::study

// The convergence verdict of a flutter result (solver.hpp: ConvergenceVerdict, FlutterResult::converged).
#include "whirl/flutter/solver.hpp"

#include <fmt/format.h>

#include <limits>

namespace whirl::flutter {

ConvergenceVerdict assessConvergence(const FlutterResult& r) {
    ConvergenceVerdict v;
    const FlutterPoint* crit = nullptr;
    for (const auto& f : r.flutter_points)
        if (f.onset && (!crit || f.V < crit->V)) crit = &f;
    if (crit) v.v_critical = crit->V;
    const double vc = crit ? crit->V : std::numeric_limits<double>::infinity();
    if (crit && !crit->converged)
        v.issues.push_back(fmt::format("the lowest onset (mode {}, V = {:.6g} m/s) was not located: interpolated between speeds",
                                       crit->mode + 1, crit->V));
    if (crit && crit->extrapolated)
        v.issues.push_back(fmt::format("the lowest onset (mode {}, V = {:.6g} m/s, f = {:.4g} Hz) rests on a TM extrapolated beyond "
                                       "its speed or frequency table",
                                       crit->mode + 1, crit->V, crit->f_hz));
    for (const auto& f : r.flutter_points) {
        if (&f == crit || f.converged) continue;
        if (f.V <= vc) v.issues.push_back(fmt::format("flutter point of mode {} near V = {:.6g} m/s not located", f.mode + 1, f.V));
        else ++v.beyond_critical;
    }
    for (const auto& b : r.modes)
        for (const auto& p : b.points) {
            if (p.converged) continue;
            if (p.V <= vc) v.issues.push_back(fmt::format("mode {} at V = {:.6g} m/s: root not converged", b.index + 1, p.V));
            else ++v.beyond_critical;
        }
    v.critical_ok = v.issues.empty();
    return v;
}

bool FlutterResult::converged() const {
    for (const auto& b : modes)
        for (const auto& p : b.points)
            if (!p.converged) return false;
    for (const auto& f : flutter_points)
        if (!f.converged) return false;
    return true;
}

}  // namespace whirl::flutter

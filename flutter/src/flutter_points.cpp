// Flutter points: the changes of stability on the tracked branches, located in V (flutter_points.hpp).
#include "flutter_points.hpp"

#include "flutter_system.hpp"

#include "whirl/roots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace whirl::flutter {

namespace {
// +1 unstable, 0 neutral or stable (see SolverOptions::neutral_g); the value whose zero is the crossing
int unstable(const RootPoint& p, const SolverOptions& opt, double omega_ref) {
    if (p.oscillatory) return p.g > opt.neutral_g ? 1 : 0;
    return p.sigma > 0.5 * opt.neutral_g * omega_ref ? 1 : 0;
}
}  // namespace

std::vector<FlutterPoint> findFlutterPoints(const FlutterResult& r, const SolverOptions& opt) {
    std::vector<FlutterPoint> pts;
    for (const auto& b : r.modes) {
        if (b.points.empty()) continue;
        const RootPoint& p0 = b.points.front();
        if (unstable(p0, opt, r.omega_ref)) {
            FlutterPoint fp;
            fp.mode = b.index;
            fp.V = p0.V;
            fp.omega = p0.omega;
            fp.f_hz = p0.f_hz;
            fp.onset = true;
            fp.below_range = true;
            fp.divergence = !p0.oscillatory;
            fp.converged = p0.converged;
            fp.shape = p0.shape;
            pts.push_back(fp);
        }
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const RootPoint &a = b.points[i], &c = b.points[i + 1];
            const int ua = unstable(a, opt, r.omega_ref), uc = unstable(c, opt, r.omega_ref);
            if (ua == uc) continue;
            const bool useG = a.oscillatory && c.oscillatory;
            const double ya = useG ? a.g : a.sigma, yc = useG ? c.g : c.sigma;
            const double t = yc != ya ? std::clamp(-ya / (yc - ya), 0.0, 1.0) : 0.5;
            FlutterPoint fp;
            fp.mode = b.index;
            fp.V = a.V + t * (c.V - a.V);
            fp.omega = a.omega + t * (c.omega - a.omega);
            fp.f_hz = fp.omega / (2.0 * kPi);
            fp.onset = uc == 1;
            // a crossing next to a non-oscillatory root is a divergence when the unstable side is non-oscillatory
            fp.divergence = uc == 1 ? !c.oscillatory : !a.oscillatory;
            if (fp.divergence) fp.omega = fp.f_hz = 0.0;
            fp.converged = false;  // interpolated; solveFlutter sets it after refinement
            fp.interval = static_cast<int>(i);
            fp.shape = uc == 1 ? c.shape : a.shape;
            pts.push_back(fp);
        }
    }
    std::sort(pts.begin(), pts.end(), [](const FlutterPoint& x, const FlutterPoint& y) { return x.V < y.V; });
    return pts;
}

namespace detail {

void refineCrossings(const ModalModel& model, const SolverOptions& opt, const std::vector<std::vector<Root>>& states, Tracker& tr,
                     FlutterResult& res) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (auto& fp : res.flutter_points) {
        if (fp.below_range) {
            tr.warn(fmt::format("flutter ({}): mode {} is already unstable at the first speed V = {:.6g} m/s{}: "
                                "its onset lies at or below it; lower the start of the speed range",
                                toString(opt.method), fp.mode + 1, fp.V, fp.divergence ? " (divergence, f = 0)" : ""));
            continue;
        }
        // static divergence is located on the static stiffness itself (findDivergencePoints, merged below)
        if (fp.divergence) continue;
        const auto& pts = res.modes[fp.mode].points;
        const std::size_t i = static_cast<std::size_t>(fp.interval);
        if (fp.interval < 0 || i + 1 >= pts.size()) continue;
        fp.extrapolated = pts[i].extrapolated || pts[i + 1].extrapolated;
        if (!opt.refine_crossings) continue;
        // bracket [V_i, V_i+1] of this crossing on its branch; TOMS 748 on sigma(V), each evaluation a root
        // refined from the nearer bracketing root with the prediction interpolated in V
        const double Va = pts[i].V, Vb = pts[i + 1].V;
        const Root ra = states[i][fp.mode], rb = states[i + 1][fp.mode];
        Root last = rb;
        std::string why;
        const std::function<double(double)> fun = [&](double V) {
            const double t = (V - Va) / (Vb - Va);
            const Root& near = t < 0.5 ? ra : rb;
            const cdouble sp = ra.s + t * (rb.s - ra.s);
            const Root rm = tr.single(V, near, sp);
            if (!rm.converged || mac(rm.q, near.q) < 0.5) {
                why = fmt::format("the root at V = {:.6g} m/s {}", V,
                                  rm.converged ? "jumped to another mode (MAC < 0.5)" : "did not converge");
                return kNaN;
            }
            last = rm;
            return rm.s.real();
        };
        const double fa = pts[i].sigma, fb = pts[i + 1].sigma;
        RootOptions ro;
        ro.x_tol_rel = opt.crossing_tolerance;
        ro.max_iterations = 60;
        RootResult rr = findRoot(fun, Va, Vb, fa, fb, ro);
        if (!rr.bracketed) {
            // no sign change of sigma although the stability changes: one end lies inside the neutral band (e.g. the
            // first speed is the flutter speed itself): the crossing is that end
            const double sa = std::abs(fa), sb = std::abs(fb);
            const double band = 0.5 * opt.neutral_g * std::max(std::abs(sa < sb ? ra.s.imag() : rb.s.imag()), res.omega_ref);
            if (std::min(sa, sb) <= band) {
                rr.x = sa < sb ? Va : Vb;
                rr.converged = true;
                last = sa < sb ? ra : rb;
            }
        }
        if (!rr.converged) {
            fp.converged = false;
            tr.warn(fmt::format("flutter ({}): mode {} crossing near V = {:.6g} m/s: refinement failed ({}), "
                                "using the interpolated value",
                                toString(opt.method), fp.mode + 1, fp.V, why.empty() ? rr.message : why));
            continue;
        }
        fp.V = rr.x;
        fp.converged = true;
        const Root rm = tr.single(rr.x, last, last.s);
        fp.omega = rm.s.imag();
        fp.f_hz = fp.omega / (2.0 * kPi);
        if (rm.converged) fp.shape = normalised(rm.q);
        fp.extrapolated = FlutterTerms(model, rr.x).extrapolated(std::max(fp.omega, 0.0));
    }
}

}  // namespace detail

}  // namespace whirl::flutter

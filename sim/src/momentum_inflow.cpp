// The steady momentum inflow (momentum_inflow.hpp): annulus blade-element momentum theory, one bracketed root per
// strip, alternated with the modal equilibrium. SimTK translation unit: no Eigen here.
#include "momentum_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/roots.hpp"
#include "whirl/sim/aero.hpp"

namespace whirl::sim {

namespace {
// Roots of n independent scalar equations g_i(x_i) = 0 (g(x, r) fills every r_i, and r_i depends on x_i
// only), each g_i continuous with g_i -> -inf / +inf as x_i -> -inf / +inf (true of the momentum residual,
// whose momentum term grows as x^2 faster than the strip force). Per equation Whirl's one bracketed root
// finder (whirl/roots.hpp: a bracket search from x0_i in the direction the residual's sign asks for, then
// TOMS 748) to xtol_i; a root that does not converge is an error naming the strip.
std::vector<double> solveIndependentRoots(const std::function<void(const std::vector<double>&, std::vector<double>&)>& g,
                                          const std::vector<double>& x0, const std::vector<double>& step,
                                          const std::vector<double>& xtol, const std::string& what) {
    const std::size_t n = x0.size();
    std::vector<double> x = x0, r(n);
    g(x, r);
    const std::vector<double> r0 = r;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(r0[i])) throw Error(fmt::format("{}: non-finite residual at strip {} (x = {:g})", what, i + 1, x0[i]));
        if (r0[i] == 0.0) continue;
        std::vector<double> xi = x;  // the other strips do not enter r_i
        auto fi = [&](double v) {
            xi[i] = v;
            g(xi, r);
            if (!std::isfinite(r[i])) throw Error(fmt::format("{}: non-finite residual at strip {} (x = {:g})", what, i + 1, v));
            return r[i];
        };
        RootOptions ro;
        ro.x_tol_rel = 0.0;
        ro.x_tol_abs = xtol[i];
        ro.max_iterations = 200;
        const double dir = r0[i] < 0 ? 1.0 : -1.0;
        const RootResult rr = findRootFrom(fi, x0[i], dir * step[i], -1e12, 1e12, ro);
        if (!rr.converged)
            throw Error(fmt::format("{}: the root search did not converge for strip {} ({})", what, i + 1, rr.message));
        x[i] = rr.x;
    }
    return x;
}
}  // namespace

MomentumInflow solveMomentumInflow(const BladeForce& f, const SimTK::State& s, const PropellerDefinition& prop,
                                   const SimSettings& set, const std::vector<double>& eta,
                                   const std::function<void(const std::vector<double>& vi)>& solveEta) {
    const int n = f.data().n_modes;
    const std::vector<double> zero(n, 0.0);
    MomentumInflow out;
    const auto& strips = f.data().strips;
    const std::size_t ns = strips.size();
    const double V = set.v, rho = set.rho, Nb = prop.n_blades;
    std::vector<double> step(ns), xtol(ns);
    double wmax = 0;
    for (std::size_t i = 0; i < ns; ++i) {
        const double W = std::hypot(V, prop.omega * strips[i].geom.r);
        wmax = std::max(wmax, W);
        step[i] = std::max(0.02 * W, 0.1);
        xtol[i] = 1e-12 * std::max(W, 1.0);
    }
    std::vector<double> vi(ns, 0.0);
    const int max_outer = 100;
    bool converged = false;
    double dv = 0;
    for (int it = 1; it <= max_outer && !converged; ++it) {
        if (n > 0) solveEta(vi);
        auto g = [&](const std::vector<double>& v, std::vector<double>& r) {
            const auto ev = f.calcResponse(s, eta, zero, v, true);
            r.resize(ns);
            for (std::size_t i = 0; i < ns; ++i)
                r[i] = rho > 0 ? annulusMomentumThrust(rho, V, v[i], strips[i].geom.r, strips[i].geom.width) -
                                     Nb * ev.strips[i].axial_force
                               : v[i];  // vacuum: no air, no induced velocity
        };
        const std::vector<double> vn = solveIndependentRoots(g, vi, step, xtol, "momentum inflow (annulus BEM)");
        dv = 0;
        for (std::size_t i = 0; i < ns; ++i) dv = std::max(dv, std::abs(vn[i] - vi[i]));
        vi = vn;
        out.iterations = it;
        converged = n == 0 || dv <= 1e-10 * std::max(wmax, 1.0);
    }
    if (!converged)
        throw Error(fmt::format("steady state with momentum inflow at V = {:.4g} m/s, pitch {:.3f} deg: the inflow / "
                                "modal-equilibrium iteration did not converge in {} iterations (last change of v_i "
                                "{:.3g} m/s)",
                                V, set.pitch_075 * kRadToDeg, max_outer, dv));
    if (n > 0) solveEta(vi);  // the equilibrium at the final induced velocities
    double sw = 0;
    for (std::size_t i = 0; i < ns; ++i) {
        const double w = strips[i].geom.r * strips[i].geom.width;  // annulus area / 2 pi
        out.mean_induced_velocity += w * vi[i];
        sw += w;
    }
    out.mean_induced_velocity /= sw;
    out.mean_axial_induction = V > 0 ? out.mean_induced_velocity / V : 0.0;
    out.vi = std::move(vi);
    return out;
}

}  // namespace whirl::sim

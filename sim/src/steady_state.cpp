// The steady state of the propeller (PropellerSimulation::solveSteady): the blade's equilibrium in the rotating frame
// (Newton, KINSOL), with the momentum inflow where asked (momentum_inflow.hpp), the isolated blade's state matrix and
// the steady loads of all blades. SimTK translation unit: no Eigen here.
#include <algorithm>
#include <cmath>

#include "momentum_inflow.hpp"
#include "propeller_sim_impl.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

PropellerSimulation::Steady PropellerSimulation::Impl::calcSteady() const {
    const Impl& m = *this;
    const int n = m.data.n_modes;
    Steady st;
    SteadyState& out = st.state;
    // the first guess: the undeformed blade (chain: every joint at zero)
    st.eta.assign(m.chain ? 3 * m.set.n_segments : n, 0.0);
    // the steady state is the same for every blade (axial flow): solve on blade 0 alone
    const ChainBladeData* cd = m.chain.get();
    const bool momentum = m.set.inflow == Inflow::Momentum;
    st.vi.clear();
    // (momentum inflow: the induced velocities are the solver's trial values, given to each evaluation)
    PropellerSystem bs(m.prop, m.data, m.set, {0}, HubMotion::none(), std::vector<double>(n, 0.0), {},
                       momentum ? std::vector<double>(m.data.strips.size(), 0.0) : std::vector<double>(), cd);
    State& s = bs.state;
    bs.system.prescribe(s);  // prescribed q, u at the state's time (the integrators do this themselves)
    bs.system.realize(s, Stage::Velocity);
    // modal equilibrium at the induced velocities vi, Newton from st.eta
    const std::vector<double> zero(n, 0.0);
    double ftol = 0;
    auto solveEta = [&](const std::vector<double>& vi) {
        const BladeForce& f = *bs.prop->force.front();
        auto residual = [&](const std::vector<double>& eta, std::vector<double>& r) { r = f.calcResponse(s, eta, zero, vi, false).etadd; };
        if (ftol == 0) {  // scale: accelerations ~ omega_1^2 * eta; tolerance relative to the centrifugal forcing
            std::vector<double> r0;
            residual(std::vector<double>(n, 0.0), r0);
            double f0 = 0;
            for (double v : r0) f0 = std::max(f0, std::abs(v));
            ftol = std::max(1e-12, 1e-11 * f0);
        }
        const NonlinearResult nr = solveNonlinear(residual, st.eta, ftol, "steady state of the modal blade");
        st.eta = nr.x;
        out.iterations += nr.iterations;
        out.residual = nr.residual;
    };
    if (cd) {  // chain: Newton on the joint angles, residual = joint accelerations at zero joint speeds
        const NonlinearResult nr = bs.prop->chain.front()->solveEquilibrium(bs.system, s, st.eta);
        st.eta = nr.x;
        out.iterations = nr.iterations;
        out.residual = nr.residual;
        // the isolated chain blade's state matrix at its equilibrium (see SteadyState)
        out.blade_state_matrix = bs.prop->chain.front()->stateMatrix(bs.system, s);
    } else if (!momentum) {
        if (n > 0) solveEta(st.vi);  // (st.eta: zero)
    } else {
        // Annulus momentum inflow (see Inflow), alternated with the modal equilibrium
        const MomentumInflow mi = solveMomentumInflow(*bs.prop->force.front(), s, m.prop, m.set, st.eta, solveEta);
        st.vi = mi.vi;
        out.inflow_iterations = mi.iterations;
        out.mean_induced_velocity = mi.mean_induced_velocity;
        out.mean_axial_induction = mi.mean_axial_induction;
    }
    if (!cd && n > 0) {  // the isolated blade's state matrix at the steady state (see SteadyState)
        const BladeForce& f = *bs.prop->force.front();
        const int N2 = 2 * n;
        out.blade_state_matrix.assign(static_cast<std::size_t>(N2) * N2, 0.0);
        for (int k = 0; k < n; ++k) {
            out.blade_state_matrix[static_cast<std::size_t>(k) * N2 + n + k] = 1.0;  // d eta / dt = eta'
        }
        for (int j = 0; j < N2; ++j) {
            const double h = 1e-6;
            std::vector<double> ep = st.eta, em = st.eta, dp = zero, dm = zero;
            if (j < n) {
                ep[j] += h;
                em[j] -= h;
            } else {
                dp[j - n] += h;
                dm[j - n] -= h;
            }
            const std::vector<double> ap = f.calcResponse(s, ep, dp, st.vi, false).etadd,
                                      am = f.calcResponse(s, em, dm, st.vi, false).etadd;
            for (int k = 0; k < n; ++k) out.blade_state_matrix[static_cast<std::size_t>(n + k) * N2 + j] = (ap[k] - am[k]) / (2 * h);
        }
    }
    st.alpha.clear();  // steady angles of attack: the reference of the unsteady-lift lag states
    if (!cd)
        for (const auto& strip : bs.prop->force.front()->calcResponse(s, st.eta, std::vector<double>(n, 0.0), st.vi, true).strips)
            st.alpha.push_back(strip.alpha);
    out.eta = st.eta;
    // loads: N identical blades in axial flow, all in one system
    PropellerSystem b(m.prop, m.data, m.set, m.allBlades(), HubMotion::none(), st.eta, st.alpha, st.vi, cd);
    b.system.prescribe(b.state);
    b.system.realize(b.state, Stage::Acceleration);
    std::array<double, 6> load = b.hubLoads(b.state);
    if (cd) {
        out.strips = b.prop->chain.front()->strips(b.state);
        out.tip = b.prop->chain.front()->tip(b.state);
    } else {
        out.strips = b.prop->force.front()->calcResponse(b.state, st.eta, std::vector<double>(n, 0.0), true).strips;
    }
    mirrorLoads(load);
    out.load = load;
    out.thrust = load[0];
    out.torque = -rotationSign(m.prop.rotation) * load[3];
    out.power = out.torque * m.prop.omega;
    for (const auto& st : out.strips) {
        out.max_abs_cl = std::max(out.max_abs_cl, std::abs(st.cl));
        out.stalled = out.stalled || st.at_cl_max;
    }
    for (int k = 0; k < n; ++k) {
        out.tip[0] += m.data.tip_flap[k] * st.eta[k];
        out.tip[1] += m.data.tip_lag[k] * st.eta[k];
        out.tip[2] += m.data.tip_torsion[k] * st.eta[k];
    }
    return st;
}

}  // namespace whirl::sim

#include "whirl/sim/trim.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "whirl/error.hpp"
#include "whirl/roots.hpp"

namespace whirl::sim {

TrimLaw parseTrimLaw(const std::string& s) {
    if (s == "windmill") return TrimLaw::Windmill;
    if (s == "power") return TrimLaw::Power;
    if (s == "tq") return TrimLaw::ThrustOverQ;
    throw InputError("command line", 0, "--trim", "must be one of windmill|power|tq", s);
}

const char* toString(TrimLaw t) {
    switch (t) {
        case TrimLaw::Windmill: return "windmill";
        case TrimLaw::Power: return "power";
        case TrimLaw::ThrustOverQ: return "tq";
    }
    return "?";
}

double trimTarget(TrimLaw law, const OperatingDefinition& op, double v, double rho) {
    switch (law) {
        case TrimLaw::Windmill: return 0.0;
        case TrimLaw::Power: {
            const double v0 = op.ramp_v0 * op.v_dive, v1 = op.ramp_v1 * op.v_dive;
            double f = 1.0;
            if (v <= v0) f = op.ramp_fraction;
            else if (v < v1) f = op.ramp_fraction + (1 - op.ramp_fraction) * (v - v0) / (v1 - v0);
            return f * op.p_max;
        }
        case TrimLaw::ThrustOverQ: return op.t_over_q * 0.5 * rho * v * v;
    }
    return 0.0;
}

namespace {
void fillCoefficients(const PropellerDefinition& p, double rho, double v, TrimPoint& tp) {
    const double n = p.omega / (2 * kPi), D = 2 * p.tipRadius();
    const SteadyState& s = tp.steady;
    tp.j = v / (n * D);
    tp.ct = rho > 0 ? s.thrust / (rho * n * n * std::pow(D, 4)) : 0.0;
    tp.cp = rho > 0 ? s.power / (rho * n * n * n * std::pow(D, 5)) : 0.0;
    tp.efficiency = s.power > 0 ? s.thrust * v / s.power : 0.0;
}

double residualOf(TrimLaw law, const SteadyState& s, double target) {
    switch (law) {
        case TrimLaw::Windmill: return s.torque;
        case TrimLaw::Power: return s.power - target;
        case TrimLaw::ThrustOverQ: return s.thrust - target;
    }
    return 0;
}
}  // namespace

BladeStability bladeAloneStability(const SteadyState& st) {
    BladeStability b;
    const std::size_t m = st.blade_state_matrix.size();
    const int n2 = static_cast<int>(std::lround(std::sqrt(static_cast<double>(m))));
    if (m == 0 || static_cast<std::size_t>(n2) * n2 != m) {
        b.kind = "not computed";
        return b;
    }
    Eigen::MatrixXd A(n2, n2);
    for (int i = 0; i < n2; ++i)
        for (int j = 0; j < n2; ++j) A(i, j) = st.blade_state_matrix[static_cast<std::size_t>(i) * n2 + j];
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    int k = 0;
    for (int i = 1; i < ev.size(); ++i)
        if (ev(i).real() > ev(k).real()) k = i;
    const std::complex<double> l = ev(k);
    b.computed = true;
    b.max_real_1_s = l.real();
    b.freq_hz = std::abs(l.imag()) / (2 * kPi);
    b.damping_ratio = std::abs(l) > 0 ? -l.real() / std::abs(l) : 0.0;
    b.stable = !(l.real() > 0);
    // a real root: |Im| below 1e-9 of the largest |lambda| (round-off of the eigen solver)
    const double scale = ev.cwiseAbs().maxCoeff();
    b.kind = b.stable ? "stable" : (std::abs(l.imag()) <= 1e-9 * scale ? "divergence" : "flutter");
    return b;
}

namespace {
void checkBlade(TrimPoint& tp) {
    tp.blade = bladeAloneStability(tp.steady);
    if (tp.blade.computed && !tp.blade.stable)
        spdlog::warn("V = {:.4g} m/s, pitch {:.3f} deg: the blade alone is unstable ({}: largest real part {:.4g} 1/s at "
                     "{:.3f} Hz), independent of any whirl",
                     tp.v, tp.pitch_075 * kRadToDeg, tp.blade.kind, tp.blade.max_real_1_s, tp.blade.freq_hz);
}
}  // namespace

TrimPoint steadyAtPitch(const PropellerDefinition& prop, const SimSettings& base, double v, double pitch_075) {
    SimSettings set = base;
    set.v = v;
    set.pitch_075 = pitch_075;
    PropellerSimulation sim(prop, set);
    TrimPoint tp;
    tp.v = v;
    tp.pitch_075 = pitch_075;
    tp.steady = sim.solveSteady();
    tp.evaluations = 1;
    fillCoefficients(prop, set.rho, v, tp);
    checkBlade(tp);
    return tp;
}

TrimPoint trimPropeller(const PropellerDefinition& prop, const SimSettings& base, TrimLaw law,
                        const OperatingDefinition& op, double v) {
    if (!(v > 0)) throw Error(fmt::format("trim: flight speed must be > 0 (got {:g} m/s)", v));
    if (!(base.rho > 0)) throw Error(fmt::format("trim: air density must be > 0 (got {:g} kg/m^3)", base.rho));
    const double target = trimTarget(law, op, v, base.rho);
    int evals = 0;
    // a steady state that fails ends the trim with an error naming the pitch (the root search never takes a
    // failed evaluation for a root, whirl/roots.hpp)
    auto eval = [&](double pitch, SteadyState* keep = nullptr) {
        SimSettings set = base;
        set.v = v;
        set.pitch_075 = pitch;
        SteadyState s;
        try {
            const PropellerSimulation sim(prop, set);
            s = sim.solveSteady();
        } catch (const Error& e) {
            throw Error(fmt::format("trim '{}' at V = {:.4g} m/s failed: the steady state at the blade pitch {:.4f} deg (0.75 R) "
                                    "could not be solved: {}",
                                    toString(law), v, pitch * kRadToDeg, e.what()));
        }
        ++evals;
        const double r = residualOf(law, s, target);
        if (keep) *keep = s;
        return r;
    };
    // first guess: the inflow angle at 0.75 R (zero angle of attack there)
    const double phi75 = std::atan2(v, prop.omega * 0.75 * prop.tipRadius());
    double a = base.pitch_075 != 0.0 ? base.pitch_075 : phi75;
    const double lo_lim = -20 * kDegToRad, hi_lim = 79 * kDegToRad, step = 2 * kDegToRad;
    a = std::clamp(a, lo_lim, hi_lim);
    double fa = eval(a);
    // bracket: the residual grows with pitch (more angle of attack: more thrust and torque)
    double b = a, fb = fa;
    double rmin = fa, rmax = fa;
    const double dir = fa > 0 ? -1.0 : 1.0;
    bool found = false;
    while (true) {
        const double nb = b + dir * step;
        if (nb < lo_lim || nb > hi_lim) break;
        a = b;
        fa = fb;
        b = nb;
        fb = eval(b);
        rmin = std::min(rmin, fb);
        rmax = std::max(rmax, fb);
        if ((fa > 0) != (fb > 0)) {
            found = true;
            break;
        }
    }
    if (!found && fa != 0.0)
        throw Error(fmt::format("trim '{}' at V = {:.4g} m/s cannot be reached: target {} = {:.6g}; over the blade pitch "
                                "range {:.0f} .. {:.0f} deg at 0.75 R the reachable values span {:.6g} .. {:.6g}",
                                toString(law), v, law == TrimLaw::Windmill ? "torque" : law == TrimLaw::Power ? "power" : "thrust",
                                target, lo_lim * kRadToDeg, hi_lim * kRadToDeg, rmin + target, rmax + target));
    // the pitch between a and b: Alefeld-Potra-Shi (TOMS 748, whirl/roots.hpp); converged when the bracket is below
    // 1e-12 rad and the residual is no larger than at the bracket ends
    RootOptions ro;
    ro.x_tol_rel = 0.0;
    ro.x_tol_abs = 1e-12;
    ro.max_iterations = 100;
    const RootResult rr = findRoot([&](double p) { return eval(p); }, a, b, fa, fb, ro);
    const double c = rr.x;
    TrimPoint tp;
    tp.v = v;
    tp.law = law;
    tp.target = target;
    tp.pitch_075 = c;
    tp.residual = eval(c, &tp.steady);
    tp.evaluations = evals;
    tp.converged = rr.converged;
    if (!rr.converged) {
        tp.message = rr.message;
        spdlog::warn("trim '{}' at V = {:.4g} m/s NOT CONVERGED: {} (pitch {:.6f} deg, residual {:.3g})", toString(law), v,
                     rr.message, c * kRadToDeg, tp.residual);
    }
    fillCoefficients(prop, base.rho, v, tp);
    if (tp.steady.stalled)
        spdlog::warn("trim '{}' at V = {:.4g} m/s: a strip is at |C_L| = C_L,max (max |C_L| = {:.3f})", toString(law), v,
                     tp.steady.max_abs_cl);
    checkBlade(tp);
    return tp;
}

double trimmedPitch(const TrimPoint& tp) {
    if (!tp.converged)
        throw Error(fmt::format("trim '{}' at V = {:.4g} m/s did not converge ({}; pitch {:.6f} deg, residual {:.3g}): a pitch that "
                                "is not a trim is not used; check the trim's target and the blade pitch range (whirl trim reports "
                                "the reachable values)",
                                toString(tp.law), tp.v, tp.message, tp.pitch_075 * kRadToDeg, tp.residual));
    return tp.pitch_075;
}

}  // namespace whirl::sim

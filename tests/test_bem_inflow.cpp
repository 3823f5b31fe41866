// Induced axial inflow from annulus momentum theory (SimSettings::inflow = Inflow::Momentum, an option beyond
// the thesis): the Simbody model's steady thrust and torque against an independent annulus blade-element
// momentum (BEM) solution; the default (Inflow::None) is the thesis' strip model; the induced velocity
// lowers the thrust of a propulsive propeller; the frozen inflow is what the time simulation uses.
// References: Glauert, "Airplane propellers", in Durand (ed.), Aerodynamic Theory, Vol. IV, Div. L (1935):
// blade-element momentum theory, dT = 4 pi r rho V^2 (1 + a) a dr; Buhl, "A new empirical relationship between
// thrust coefficient and induction factor for the turbulent windmill state", NREL/TP-500-36834 (2005):
// C_T = 8/9 + (4F - 40/9) a + (50/9 - 4F) a^2 for a > 0.4 (turbine notation), here F = 1 (no tip loss).
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "whirl/error.hpp"
#include "whirl/sim/aero.hpp"
#include "whirl/sim/propeller_sim.hpp"
#include "whirl/sim/trim.hpp"

using namespace whirl;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }

SimSettings rigid(double v, double pitch_deg, Inflow inflow) {
    SimSettings s;
    s.blades = BladeModel::Rigid;
    s.v = v;
    s.pitch_075 = pitch_deg * kDegToRad;
    s.inflow = inflow;
    return s;
}

// Independent annulus BEM of the rigid propeller on the model's strips (equal widths from the root to the
// tip, strip at the middle), using only the stations (chord, twist), the pitch at 0.75 R and the strip-theory
// constants: per annulus, bisection on the axial induction factor a (inflow V (1 + a), no swirl, no tip
// loss) of momentum thrust minus blade-element thrust; Glauert's empirical turbulent-wake correction (Buhl's
// form, F = 1) for a < -0.4.
struct Bem {
    double T = 0, Q = 0;
    std::vector<double> a;  // per annulus
};
// induced = false: a = 0 in every annulus (the thesis' plain strip quadrature).
Bem annulusBem(const PropellerDefinition& p, double V, double pitch075, double rho, bool induced = true) {
    const auto& st = p.blade.stations;
    auto lin = [&](double r, auto get) { return whirl::test::stationLinear(p, r, get); };
    const double R = st.back().r, r0 = st.front().r, dr = (R - r0) / p.aero.n_strips;
    const double coll = pitch075 - lin(0.75 * R, [](const Station& s) { return s.twist; });
    const int N = p.n_blades;
    Bem out;
    for (int i = 0; i < p.aero.n_strips; ++i) {
        const double r = r0 + (i + 0.5) * dr;
        const double c = lin(r, [](const Station& s) { return s.chord; });
        const double beta = coll + lin(r, [](const Station& s) { return s.twist; });
        const double ut = p.omega * r;
        auto element = [&](double a, double& dT, double& dQ) {
            const double ua = V * (1 + a), phi = std::atan2(ua, ut), W2 = ua * ua + ut * ut;
            const double cl = std::clamp(p.aero.cl_alpha * (beta - phi), -p.aero.cl_max, p.aero.cl_max);
            const double L = 0.5 * rho * W2 * c * dr * cl, D = 0.5 * rho * W2 * c * dr * p.aero.cd_min;
            dT = N * (L * std::cos(phi) - D * std::sin(phi));
            dQ = N * r * (L * std::sin(phi) + D * std::cos(phi));
        };
        auto momentum = [&](double a) {
            const double q_area = 0.5 * rho * V * V * 2 * kPi * r * dr;
            if (a >= -0.4) return q_area * 4 * a * (1 + a);
            const double at = -a;  // turbine notation
            return -q_area * (8.0 / 9.0 - 4.0 / 9.0 * at + 14.0 / 9.0 * at * at);
        };
        auto f = [&](double a) {
            double dT, dQ;
            element(a, dT, dQ);
            return momentum(a) - dT;
        };
        double lo = -0.5, hi = 0.5;
        while (f(lo) > 0) lo *= 2;
        while (f(hi) < 0) hi *= 2;
        if (!induced) lo = hi = 0;
        for (int it = 0; it < 200 && induced; ++it) {
            const double mid = 0.5 * (lo + hi);
            (f(mid) < 0 ? lo : hi) = mid;
        }
        const double a = 0.5 * (lo + hi);
        double dT, dQ;
        element(a, dT, dQ);
        out.T += dT;
        out.Q += dQ;
        out.a.push_back(a);
    }
    return out;
}
}  // namespace

TEST(BemInflow, MomentumRelationAndTurbulentWakeCorrection) {
    const double rho = 1.2, V = 100, r = 0.8, dr = 0.1, A = 2 * kPi * r * dr;
    // the momentum relation in the propeller and light windmill states
    for (double a : {-0.39, -0.2, 0.0, 0.3, 1.5})
        EXPECT_NEAR(annulusMomentumThrust(rho, V, a * V, r, dr), 4 * kPi * r * rho * (V + a * V) * a * V * dr, 1e-9 * A * V * V);
    // value and slope continuous at a = -0.4, increasing everywhere (a unique induced velocity)
    const double v0 = kTurbulentWakeInduction * V, h = 1e-6;
    EXPECT_NEAR(annulusMomentumThrust(rho, V, v0 - 1e-12, r, dr), annulusMomentumThrust(rho, V, v0, r, dr), 1e-9 * A * V * V);
    const double s_lo = (annulusMomentumThrust(rho, V, v0 - h, r, dr) - annulusMomentumThrust(rho, V, v0 - 2 * h, r, dr)) / h;
    const double s_hi = (annulusMomentumThrust(rho, V, v0 + 2 * h, r, dr) - annulusMomentumThrust(rho, V, v0 + h, r, dr)) / h;
    EXPECT_NEAR(s_lo, s_hi, 1e-5 * std::abs(s_hi));
    double prev = annulusMomentumThrust(rho, V, -3 * V, r, dr);
    for (double a = -2.99; a < 3; a += 0.01) {
        const double t = annulusMomentumThrust(rho, V, a * V, r, dr);
        EXPECT_GT(t, prev) << "a " << a;
        prev = t;
    }
    // turbine notation C_T(a_t) of Buhl at a_t = 0.6 (F = 1): 8/9 - 4/9 0.6 + 14/9 0.36
    EXPECT_NEAR(-annulusMomentumThrust(rho, V, -0.6 * V, r, dr) / (0.5 * rho * V * V * A), 8.0 / 9 - 2.4 / 9 + 5.04 / 9, 1e-12);
}

TEST(BemInflow, RigidSteadyMatchesIndependentAnnulusBem) {
    const PropellerDefinition& p = reference();
    const double rho = p.operating.rho;
    bool propulsive = false, windmilling = false, turbulent = false;
    // (V, pitch at 0.75 R): propulsive at 0.3 V_D and V_D, windmilling (below the windmill pitch) at V_D,
    // braking at 1.4 V_D, a stalled propulsive point at 0.2 V_D, and strongly braking points at 0.2 and 0.3 V_D
    // whose inner annuli are in the turbulent-wake state
    const std::vector<std::pair<double, double>> cases = {{42.6, 30.0}, {142.0, 50.0}, {142.0, 40.0}, {142.0, 30.0},
                                                          {198.8, 20.0}, {28.4, 45.0}, {28.4, 10.0},  {42.6, 5.0}};
    for (const auto& [V, pitch] : cases) {
        PropellerSimulation sim(p, rigid(V, pitch, Inflow::Momentum));
        const SteadyState ss = sim.solveSteady();
        const Bem ref = annulusBem(p, V, pitch * kDegToRad, rho);
        const double tscale = std::max(std::abs(ref.T), 100.0), qscale = std::max(std::abs(ref.Q), 100.0);
        EXPECT_NEAR(ss.thrust, ref.T, 1e-6 * tscale) << "V " << V << " pitch " << pitch;
        EXPECT_NEAR(ss.torque, ref.Q, 1e-6 * qscale) << "V " << V << " pitch " << pitch;
        ASSERT_EQ(ss.strips.size(), ref.a.size());
        double amin = 1e9, amax = -1e9, mean = 0, w = 0;
        for (std::size_t i = 0; i < ref.a.size(); ++i) {
            const auto& s = ss.strips[i];
            EXPECT_NEAR(s.induced_velocity, ref.a[i] * V, 1e-6 * std::max(std::abs(ref.a[i] * V), 1.0)) << "strip " << i;
            // the strip carries exactly its annulus' momentum thrust
            const double dr = (p.tipRadius() - p.blade.rootRadius()) / p.aero.n_strips;
            EXPECT_NEAR(p.n_blades * s.axial_force, annulusMomentumThrust(rho, V, s.induced_velocity, s.r, dr),
                        1e-8 * std::max(std::abs(s.axial_force), 1.0));
            amin = std::min(amin, ref.a[i]);
            amax = std::max(amax, ref.a[i]);
            mean += s.r * ref.a[i];
            w += s.r;
        }
        EXPECT_NEAR(ss.mean_axial_induction, mean / w, 1e-6 * std::max(std::abs(mean / w), 1e-3));
        std::printf("V %6.1f pitch %4.1f: T %10.2f N (BEM %10.2f) Q %9.3f N m (BEM %9.3f); a in [%.4f, %.4f], mean %.4f%s\n", V,
                    pitch, ss.thrust, ref.T, ss.torque, ref.Q, amin, amax, ss.mean_axial_induction, ss.stalled ? " stalled" : "");
        if (ss.thrust > 0 && ss.torque > 0) propulsive = true;
        if (ss.thrust < 0) windmilling = true;
        if (amin < kTurbulentWakeInduction) turbulent = true;
    }
    EXPECT_TRUE(propulsive);
    EXPECT_TRUE(windmilling);
    EXPECT_TRUE(turbulent) << "the turbulent-wake correction must be exercised by some case";
}

TEST(BemInflow, NoneIsTheThesisStripModel) {
    // the default is the thesis' model: no induced velocity anywhere, the plain blade-element quadrature
    EXPECT_EQ(SimSettings{}.inflow, Inflow::None);
    const PropellerDefinition& p = reference();
    for (double V : {42.6, 142.0}) {
        PropellerSimulation sim(p, rigid(V, 40.0, Inflow::None));
        const SteadyState ss = sim.solveSteady();
        const Bem plain = annulusBem(p, V, 40 * kDegToRad, p.operating.rho, false);
        EXPECT_NEAR(ss.thrust, plain.T, 1e-9 * std::abs(plain.T)) << "V " << V;
        EXPECT_NEAR(ss.torque, plain.Q, 1e-9 * std::abs(plain.Q)) << "V " << V;
        for (const auto& s : ss.strips) EXPECT_EQ(s.induced_velocity, 0.0);
        EXPECT_EQ(ss.mean_axial_induction, 0.0);
        EXPECT_EQ(ss.inflow_iterations, 0);
        // identical to a default-constructed run (the option adds nothing to the thesis' path)
        SimSettings d;
        d.blades = BladeModel::Rigid;
        d.v = V;
        d.pitch_075 = 40 * kDegToRad;
        PropellerSimulation sd(p, d);
        const SteadyState sd_ss = sd.solveSteady();
        EXPECT_EQ(ss.thrust, sd_ss.thrust);
        EXPECT_EQ(ss.torque, sd_ss.torque);
    }
}

TEST(BemInflow, InducedVelocityReducesPropulsiveThrust) {
    // the first design of the blade (models/examples/propeller-v1.yaml): unstalled at these pitches (the
    // calibrated blade's +56 deg root twist stalls its inner strips there)
    const PropellerDefinition& p = whirl::test::firstDesignPropeller();
    const OperatingDefinition& op = p.operating;
    // unstalled propulsive points (with C_L clipped at C_L,max the induced velocity can raise the thrust, as
    // it raises the strips' dynamic pressure)
    for (const auto& [V, pitch] : {std::pair{0.3 * op.v_dive, 25.0}, std::pair{op.v_dive, 50.0}}) {
        PropellerSimulation a(p, rigid(V, pitch, Inflow::None)), b(p, rigid(V, pitch, Inflow::Momentum));
        const SteadyState sa = a.solveSteady(), sb = b.solveSteady();
        ASSERT_GT(sa.thrust, 0);
        ASSERT_FALSE(sa.stalled);
        std::printf("V %.1f pitch %.0f: none T %.2f N Q %.3f N m; momentum T %.2f N Q %.3f N m a %.4f\n", V, pitch, sa.thrust,
                    sa.torque, sb.thrust, sb.torque, sb.mean_axial_induction);
        EXPECT_LT(sb.thrust, sa.thrust) << "V " << V;  // less angle of attack
        EXPECT_LT(sb.torque, sa.torque) << "V " << V;
        EXPECT_GT(sb.mean_axial_induction, 0.0);
        for (const auto& s : sb.strips)
            if (s.axial_force > 0) EXPECT_GT(s.induced_velocity, 0.0);
    }
    // power trim at 0.3 V_D: the same power needs more pitch and gives less thrust (induced loss)
    SimSettings base = rigid(0, 0, Inflow::None);
    const TrimPoint tn = trimPropeller(p, base, TrimLaw::Power, op, 0.3 * op.v_dive);
    base.inflow = Inflow::Momentum;
    const TrimPoint tm = trimPropeller(p, base, TrimLaw::Power, op, 0.3 * op.v_dive);
    EXPECT_GT(tm.pitch_075, tn.pitch_075);
    EXPECT_LT(tm.steady.thrust, tn.steady.thrust);
    EXPECT_LT(tm.efficiency, tn.efficiency);
    // constant T/q trim: the disc loading T / (q A) is fixed, so the mean induction is near the uniform-disc
    // momentum value 4 a (1 + a) = T / (q A) over the swept annuli A = pi (R^2 - r_root^2)
    const TrimPoint tq = trimPropeller(p, base, TrimLaw::ThrustOverQ, op, op.v_dive);
    const double R = p.tipRadius(), r0 = p.blade.rootRadius(), ct_disc = op.t_over_q / (kPi * (R * R - r0 * r0));
    const double a_uniform = 0.5 * (std::sqrt(1 + ct_disc) - 1);
    EXPECT_NEAR(tq.steady.mean_axial_induction / a_uniform, 1.0, 0.05);
    std::printf("T/q trim at V_D: mean a %.5f, uniform-disc momentum value %.5f\n", tq.steady.mean_axial_induction, a_uniform);
    std::printf("power trim 0.3 V_D: none pitch %.3f deg T %.1f N eta %.4f; momentum pitch %.3f deg T %.1f N eta %.4f a %.4f\n",
                tn.pitch_075 * kRadToDeg, tn.steady.thrust, tn.efficiency, tm.pitch_075 * kRadToDeg, tm.steady.thrust,
                tm.efficiency, tm.steady.mean_axial_induction);
}

TEST(BemInflow, FrozenInflowIsUsedInSimulate) {
    // the first design of the blade (models/examples/propeller-v1.yaml): an unstalled propulsive point
    const PropellerDefinition& p = whirl::test::firstDesignPropeller();
    const double V = 0.3 * p.operating.v_dive;  // a propulsive point with a ~ 0.3
    PropellerSimulation a(p, rigid(V, 30.0, Inflow::None)), b(p, rigid(V, 30.0, Inflow::Momentum));
    const SteadyState sa = a.solveSteady(), sb = b.solveSteady();
    const HubMotion pulse = HubMotion::raisedCosine(4, 5e-4, 1.0 / 30);  // theta
    const auto ra = a.simulate(pulse, 0.1, 1e-3), rb = b.simulate(pulse, 0.1, 1e-3);
    ASSERT_EQ(ra.size(), rb.size());
    // at t = 0 (hub at rest, before the pulse) the loads are the steady ones
    for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(rb.front().load[j], sb.load[j], 1e-9 * std::abs(sb.thrust)) << j;
        EXPECT_NEAR(ra.front().load[j], sa.load[j], 1e-9 * std::abs(sa.thrust)) << j;
    }
    // the pulse responses differ: the strips see V + v_i
    double da = 0, db = 0, diff = 0;
    for (std::size_t i = 0; i < ra.size(); ++i)
        for (int j : {1, 2, 4, 5}) {
            da = std::max(da, std::abs(ra[i].load[j] - sa.load[j]));
            db = std::max(db, std::abs(rb[i].load[j] - sb.load[j]));
            diff = std::max(diff, std::abs((rb[i].load[j] - sb.load[j]) - (ra[i].load[j] - sa.load[j])));
        }
    EXPECT_GT(da, 0.0);
    EXPECT_GT(diff, 0.05 * da);
    std::printf("theta pulse at 0.3 V_D, pitch 30 deg: max in-plane load response none %.4g, momentum %.4g, max difference %.4g\n",
                da, db, diff);
    // the frozen static loads use the same inflow: at zero hub displacement they are the steady loads
    const auto fs = b.calcFrozenStaticLoads({0, 0, 0, 0, 0, 0}, 4);
    EXPECT_NEAR(fs[0], sb.thrust, 1e-9 * std::abs(sb.thrust));
    // with the unsteady-lift option the lag states start in equilibrium with the induced inflow too
    SimSettings us = rigid(V, 30.0, Inflow::Momentum);
    us.unsteady_lift = true;
    PropellerSimulation c(p, us);
    const SteadyState sc = c.solveSteady();
    EXPECT_NEAR(sc.thrust, sb.thrust, 1e-9 * std::abs(sb.thrust));
    for (const auto& smp : c.simulate(HubMotion::none(), 0.01, 1e-3)) EXPECT_NEAR(smp.load[0], sb.thrust, 1e-6 * std::abs(sb.thrust));
}

TEST(BemInflow, ModalBladesSolveInflowAndEquilibriumTogether) {
    // the first design of the blade (models/examples/propeller-v1.yaml): positive lift on every strip at this
    // pitch, so the induced velocity lowers the thrust (the calibrated blade's outer strips carry negative lift)
    const PropellerDefinition& p = whirl::test::firstDesignPropeller();
    const double V = p.operating.v_dive;
    SimSettings set;
    set.blades = BladeModel::Modal;
    set.n_modes = 4;  // with torsion: the deflection changes the angle of attack, the inflow the deflection
    set.v = V;
    set.pitch_075 = 50 * kDegToRad;
    set.inflow = Inflow::Momentum;
    PropellerSimulation sim(p, set);
    const SteadyState ss = sim.solveSteady();
    EXPECT_GT(ss.inflow_iterations, 1);
    // both balances hold at the solution: the modal equilibrium (Newton residual) and each annulus' momentum
    EXPECT_LT(ss.residual, 1e-6);
    const double dr = (p.tipRadius() - p.blade.rootRadius()) / p.aero.n_strips;
    for (const auto& s : ss.strips)
        EXPECT_NEAR(p.n_blades * s.axial_force, annulusMomentumThrust(set.rho, V, s.induced_velocity, s.r, dr),
                    1e-6 * std::max(std::abs(p.n_blades * s.axial_force), 1.0))
            << "strip at r = " << s.r;
    // the induced velocity lowers the elastic blade's thrust as it does the rigid one's
    SimSettings none = set;
    none.inflow = Inflow::None;
    PropellerSimulation sn(p, none);
    const SteadyState sns = sn.solveSteady();
    EXPECT_LT(ss.thrust, sns.thrust);
    EXPECT_GT(ss.mean_axial_induction, 0.0);
    std::printf("modal (4 modes) V_D pitch 50: momentum T %.2f N Q %.3f N m a %.4f (%d outer iterations, %d Newton); none T %.2f "
                "Q %.3f\n",
                ss.thrust, ss.torque, ss.mean_axial_induction, ss.inflow_iterations, ss.iterations, sns.thrust, sns.torque);
    // the time run starts in equilibrium with the same frozen inflow: no hub motion, the loads stay steady
    const auto run = sim.simulate(HubMotion::none(), 0.01, 1e-3);
    for (const auto& smp : run) EXPECT_NEAR(smp.load[0], ss.thrust, 1e-5 * std::abs(ss.thrust)) << "t " << smp.t;
}

TEST(BemInflow, ChainBladesAndBadInputFailClearly) {
    const PropellerDefinition& p = reference();
    SimSettings set = rigid(142.0, 40.0, Inflow::Momentum);
    set.blades = BladeModel::Chain;
    try {
        PropellerSimulation sim(p, set);
        FAIL() << "chain blades with momentum inflow must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("chain"), std::string::npos) << e.what();
    }
    EXPECT_THROW(PropellerSimulation(p, rigid(-1.0, 40.0, Inflow::Momentum)), Error);
    EXPECT_EQ(parseInflow("none"), Inflow::None);
    EXPECT_EQ(parseInflow("momentum"), Inflow::Momentum);
    EXPECT_STREQ(toString(Inflow::Momentum), "momentum");
    EXPECT_STREQ(toString(Inflow::None), "none");
    EXPECT_THROW(parseInflow("bem"), InputError);
}

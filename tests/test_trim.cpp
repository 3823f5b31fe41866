// Trim laws (thesis §3.1.3, SPEC §4) reach their targets; the modal blade vibrates at the FE frequency in
// the spinning Simbody model; bad input gives clear errors.
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>

#include "whirl/error.hpp"
#include "whirl/roots.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/trim.hpp"

using namespace whirl;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }
// rigid-blade settings (named fields: robust against new SimSettings members)
SimSettings rigid(double rho, double pitch = 0.0) {
    SimSettings s;
    s.blades = BladeModel::Rigid;
    s.rho = rho;
    s.pitch_075 = pitch;
    return s;
}
// torque scale of the blade: the torque the lift alone would give at the 0.75 R strip, all blades
double torqueScale(const PropellerDefinition& p, double v) {
    const double r = 0.75 * p.tipRadius(), W2 = v * v + std::pow(p.omega * r, 2);
    return p.n_blades * 0.5 * p.operating.rho * W2 * p.blade.chordAt(r) * p.blade.length() * r;
}
}  // namespace

TEST(Trim, WindmillPowerAndThrustOverQReachTargets) {
    const PropellerDefinition& p = reference();
    const OperatingDefinition& op = p.operating;
    double max_dpitch = 0;
    for (double vf : {0.2, 0.5, 0.8, 1.1, 1.4}) {
        const double v = vf * op.v_dive;
        for (BladeModel bm : {BladeModel::Rigid, BladeModel::Modal}) {
            SimSettings set;
            set.blades = bm;
            set.rho = op.rho;
            const TrimPoint w = trimPropeller(p, set, TrimLaw::Windmill, op, v);
            EXPECT_LE(std::abs(w.steady.torque), 1e-6 * torqueScale(p, v)) << "V " << v;
            const TrimPoint pw = trimPropeller(p, set, TrimLaw::Power, op, v);
            EXPECT_NEAR(pw.steady.power / trimTarget(TrimLaw::Power, op, v, op.rho), 1.0, 1e-3) << "V " << v;
            const TrimPoint tq = trimPropeller(p, set, TrimLaw::ThrustOverQ, op, v);
            EXPECT_NEAR(tq.steady.thrust / (0.5 * op.rho * v * v) / op.t_over_q, 1.0, 1e-3) << "V " << v;
            // thrust-producing trims need more pitch than windmilling
            EXPECT_GT(tq.pitch_075, w.pitch_075);
            if (bm == BladeModel::Modal) {
                const TrimPoint wr = trimPropeller(p, rigid(op.rho), TrimLaw::Windmill, op, v);
                max_dpitch = std::max(max_dpitch, std::abs(w.pitch_075 - wr.pitch_075));
            }
        }
    }
    // elastic blades twist and bend under load: the windmilling pitch moves, by a few degrees at most
    std::printf("largest elastic-rigid windmill pitch difference: %.3f deg\n", max_dpitch * kRadToDeg);
    EXPECT_LT(max_dpitch, 3 * kDegToRad);
    EXPECT_GT(max_dpitch, 0.01 * kDegToRad);
}

TEST(Trim, PowerRampAndCoefficients) {
    const OperatingDefinition op;  // SPEC §4 defaults
    EXPECT_DOUBLE_EQ(trimTarget(TrimLaw::Power, op, 0.2 * 142, 1.255), 100e3);
    EXPECT_DOUBLE_EQ(trimTarget(TrimLaw::Power, op, 0.35 * 142, 1.255), 500e3);
    EXPECT_NEAR(trimTarget(TrimLaw::Power, op, 0.275 * 142, 1.255), 300e3, 1e-6);
    EXPECT_DOUBLE_EQ(trimTarget(TrimLaw::Power, op, 142, 1.255), 500e3);
    const PropellerDefinition& p = reference();
    const TrimPoint tp = steadyAtPitch(p, rigid(1.255), 142.0, 45 * kDegToRad);
    const double n = p.omega / (2 * kPi), D = 2.5;
    EXPECT_NEAR(tp.j, 142.0 / (n * D), 1e-12);
    EXPECT_NEAR(tp.ct, tp.steady.thrust / (1.255 * n * n * std::pow(D, 4)), 1e-12);
    EXPECT_NEAR(tp.cp, tp.steady.power / (1.255 * n * n * n * std::pow(D, 5)), 1e-12);
    // strip theory without induced velocity: efficiency T V / P < 1 whenever drag > 0
    if (tp.steady.power > 0) EXPECT_LT(tp.efficiency, 1.0);
}

TEST(Trim, UnreachableTrimAndBadSettingsFailClearly) {
    const PropellerDefinition& p = reference();
    OperatingDefinition op = p.operating;
    op.p_max = 50e6;  // far beyond what the blades can absorb at any pitch
    try {
        trimPropeller(p, rigid(1.255), TrimLaw::Power, op, 142.0);
        FAIL() << "unreachable trim accepted";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("cannot be reached"), std::string::npos) << m;
        EXPECT_NE(m.find("power"), std::string::npos) << m;
        EXPECT_NE(m.find("142"), std::string::npos) << m;
    }
    EXPECT_THROW(PropellerSimulation(p, rigid(-1.0)), Error);        // negative density
    EXPECT_THROW(PropellerSimulation(p, rigid(1.2, 85 * kDegToRad)), Error);  // pitch
    PropellerDefinition none = p;
    none.n_blades = 0;
    EXPECT_THROW(PropellerSimulation(none, SimSettings{}), Error);
    EXPECT_THROW(trimPropeller(p, rigid(0.0), TrimLaw::Windmill, op, 142.0), Error);
}

// A failed evaluation is never a root: the trim's pitch search (whirl/roots.hpp, TOMS 748) gets an exception of its
// residual (the steady state could not be solved) back unchanged. Before, findRoot caught it and returned x = 0 "not
// converged", and the trim went on at pitch 0 rad, flagged only by trim/converged = 0 in the TM file.
TEST(Trim, FailedEvaluationsAndUnconvergedTrimsAreErrorsNotPitches) {
    int calls = 0;
    auto residual = [&](double x) {
        ++calls;
        if (x > 0.2 && x < 0.8) throw Error("steady state of the modal blade: KINSOL failed");  // inside the bracket only
        return x - 0.5;
    };
    try {
        findRoot(residual, 0.0, 1.0, -0.5, 0.5);
        FAIL() << "a root search whose residual threw returned a result";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("KINSOL failed"), std::string::npos) << e.what();
    }
    EXPECT_GT(calls, 0);
    EXPECT_THROW(findRootFrom(residual, 0.9, -0.05, 0.0, 1.0), Error);  // the bracket search as well
    // a trim whose pitch search did not converge is refused where its pitch would be used (identification, validation)
    TrimPoint tp;
    tp.v = 142.0;
    tp.law = TrimLaw::Power;
    tp.pitch_075 = 0.61;
    EXPECT_EQ(trimmedPitch(tp), 0.61);
    tp.converged = false;
    tp.message = "bracket closed on a sign change with residual 1e4: a pole or a jump, not a root";
    try {
        trimmedPitch(tp);
        FAIL() << "an unconverged trim's pitch was used";
    } catch (const Error& e) {
        const std::string m = e.what();
        for (const char* k : {"trim 'power'", "V = 142", "did not converge", "a pole or a jump"}) EXPECT_NE(m.find(k), std::string::npos) << m;
    }
}

TEST(ModalBladeInSimbody, FreeVibrationFrequencyEqualsFE) {
    // An axial hub pulse in vacuum (raised cosine of 20 ms: its spectrum has its first zero at 100 Hz, so
    // flap 2 at 110 Hz is barely excited) sets the first flap mode ringing; after the pulse the tip oscillates
    // freely at the rotating first flap frequency of the FE (analyseModes, Coriolis and damping included).
    const PropellerDefinition& p = reference();
    const SimSettings set = whirl::test::modalInVacuum();
    PropellerSimulation sim(p, set);
    const double Tp = 0.02;
    const auto s = sim.simulate(HubMotion::raisedCosine(0, 1e-3, Tp), 0.25, 2e-4);
    // zero crossings of the flap tip deflection after the pulse (linear interpolation)
    std::vector<double> zc;
    for (std::size_t i = 1; i < s.size(); ++i)
        if (s[i - 1].t > 2 * Tp && (s[i - 1].tip[0] > 0) != (s[i].tip[0] > 0))
            zc.push_back(s[i - 1].t - s[i - 1].tip[0] * (s[i].t - s[i - 1].t) / (s[i].tip[0] - s[i - 1].tip[0]));
    ASSERT_GT(zc.size(), 10u);
    const double f_sim = (zc.size() - 1) / (2 * (zc.back() - zc.front()));
    const BeamModel beam(discretiseBlade(p.blade, p.collectiveFor(set.pitch_075)));
    const double f_fe = analyseModes(beam, p.omega, 1, p.blade.damping_ratio).modes[0].freq_hz;
    EXPECT_NEAR(f_sim / f_fe, 1.0, 0.01) << "Simbody " << f_sim << " Hz, FE " << f_fe << " Hz";
    std::printf("first flap: Simbody modal blade %.4f Hz, FE %.4f Hz\n", f_sim, f_fe);
}

// The isolated blade at the steady state (BladeStability, trim.hpp). In vacuum the modal accelerations are
// linear in (eta, eta') with the modal matrices of the FE (modal_blade.hpp: eta'' = -K eta - (G + D) eta' +
// hub terms that do not depend on eta), so the central-difference state matrix must equal [0 I; -K -(G+D)]
// to round-off; the blade alone is then stable (structural damping 0.5 %).
TEST(BladeAlone, VacuumStateMatrixIsTheModalSystem) {
    const PropellerDefinition& p = reference();
    SimSettings set = whirl::test::modalInVacuum();
    set.n_modes = 6;
    const TrimPoint tp = steadyAtPitch(p, set, 100.0, set.pitch_075);
    const ModalBladeData d = buildModalBlade(p.blade, p.aero, p.collectiveFor(set.pitch_075), p.omega, 6);
    const int n = 6, n2 = 12;
    ASSERT_EQ(tp.steady.blade_state_matrix.size(), std::size_t(n2 * n2));
    double kmax = 0;
    for (double v : d.K) kmax = std::max(kmax, std::abs(v));
    for (int i = 0; i < n2; ++i)
        for (int j = 0; j < n2; ++j) {
            double want = 0;
            if (i < n) want = (j == n + i) ? 1.0 : 0.0;
            else if (j < n) want = -d.K[(i - n) * n + j];
            else want = -(d.G[(i - n) * n + j - n] + d.D[(i - n) * n + j - n]);
            EXPECT_NEAR(tp.steady.blade_state_matrix[i * n2 + j], want, 1e-6 * kmax) << i << "," << j;
        }
    EXPECT_TRUE(tp.blade.computed);
    EXPECT_TRUE(tp.blade.stable);
    EXPECT_EQ(tp.blade.kind, "stable");
    EXPECT_LT(tp.blade.max_real_1_s, 0.0);
    // rigid blades: nothing to compute
    EXPECT_FALSE(steadyAtPitch(p, rigid(0.0, set.pitch_075), 100.0, set.pitch_075).blade.computed);
}

// With torsion in the modal blade (6 modes: the first torsion at ~5P) the quarter-stiffness blade (k_scale
// 0.25) flutters on its own at the windmilling trim in air (bending-torsion coupling of the third flap, ~106
// Hz, and the first torsion, ~137 Hz), while the nominal blade (k_scale 1) is stable there; with the three
// flap modes alone (no torsion) the soft blade is stable too.
TEST(BladeAlone, SoftBladeWithTorsionFluttersOnItsOwn) {
    PropellerDefinition soft = reference();
    soft.blade.k_scale = 0.25;
    SimSettings set;
    set.blades = BladeModel::Modal;
    set.n_modes = 6;
    set.rho = soft.operating.rho;
    const TrimPoint a = trimPropeller(soft, set, TrimLaw::Windmill, soft.operating, 80.0);
    EXPECT_TRUE(a.blade.computed);
    EXPECT_FALSE(a.blade.stable);
    EXPECT_EQ(a.blade.kind, "flutter");
    EXPECT_GT(a.blade.freq_hz, 100.0);
    EXPECT_LT(a.blade.freq_hz, 140.0);
    EXPECT_LT(a.blade.damping_ratio, 0.0);
    const TrimPoint b = trimPropeller(reference(), set, TrimLaw::Windmill, reference().operating, 80.0);
    EXPECT_TRUE(b.blade.stable) << b.blade.kind << " " << b.blade.max_real_1_s;
    set.n_modes = 3;
    const TrimPoint c = trimPropeller(soft, set, TrimLaw::Windmill, soft.operating, 80.0);
    EXPECT_TRUE(c.blade.stable) << c.blade.kind << " " << c.blade.max_real_1_s;
}

// Issue 15: an exception of the residual function passes through KINSOL as it was thrown. An InputError stays
// one (exit 2); any other exception comes back as "WHAT: the residual function failed: ITS MESSAGE", carrying it
// (std::nested_exception). Before: always Error("WHAT: the residual function failed"), the message and the class lost.
TEST(NonlinearSolve, ResidualExceptionsKeepTheirClassAndText) {
    const auto fail = [](auto e) {
        return [e](const std::vector<double>& x, std::vector<double>& r) {
            r[0] = x[0] - 1.0;
            if (x[0] > 0.5) throw e;  // after KINSOL's first steps
        };
    };
    try {
        solveNonlinear(fail(InputError("p.yaml", 12, "aero.cl_alpha", "must be > 0")), {0.0}, 1e-10, "trim");
        ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "p.yaml:12: key 'aero.cl_alpha': must be > 0");
        EXPECT_EQ(exitCodeOf(e), 2);
    }
    try {
        solveNonlinear(fail(Error("strip 3: stalled")), {0.0}, 1e-10, "trim");
        ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "trim: the residual function failed: strip 3: stalled");
        EXPECT_EQ(exitCodeOf(e), 1);
        EXPECT_FALSE(isInternal(e));
    }
    // converges when nothing throws (x = 1)
    const NonlinearResult ok = solveNonlinear([](const std::vector<double>& x, std::vector<double>& r) { r[0] = x[0] - 1.0; }, {0.0},
                                              1e-10, "trim");
    EXPECT_NEAR(ok.x[0], 1.0, 1e-9);
}

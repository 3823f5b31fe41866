// The chain blade (N rigid segments on Gimbal joints, whirl/sim/chain_blade.hpp) against the rotating
// Timoshenko FE and the modal blade built from the same section data.
// References:
//  * Rigid finite element method (lumped joint flexibility at the segment boundaries, midpoint rule on
//    the curvature): Wittbrodt, Adamiec-Wojcik & Wojciech, "Dynamics of Flexible Multibody Systems:
//    Rigid Finite Element Method", Springer 2006, ch. 2: frequencies and static deflections converge
//    as h^2; the chain here (joints at the segment boundaries, half cell at the root) likewise.
//  * Rotating-beam frequencies with centrifugal stiffening, spin softening and Coriolis coupling: the FE
//    of beam_fe.hpp (tested against Wright et al. 1982 in test_rotating_beam.cpp).
//  * Geometrically nonlinear bending-torsion coupling of a rotating blade, the torsion moment
//    (EI_lag - EI_flap) v'' w'' and its relatives (Hodges & Dowell 1974, NASA TN D-7818, Eq. 36): present
//    in the chain (exact rigid-body kinematics), absent from the linear modal blade.
//  * Matrix-pencil method for the frequencies of a free decay: Hua & Sarkar, IEEE Trans. ASSP 38(5), 1990.
//  * Strip theory of thesis §3.1.1; hub pulse of SPEC §4 (raised cosine, 5e-4 rad, width 1/30 s).
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

#include <Eigen/Dense>

#include "whirl/propeller/mass_properties.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/chain_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"
#include "whirl/sim/trim.hpp"

using namespace whirl;
using namespace whirl::propeller;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }
constexpr double kPitch = 40 * kDegToRad;  // nominal_pitch_075 of the reference propeller
constexpr double kV = 142.0;               // V_D (SPEC §4)

// Matrix-pencil fit of a free decay (sum of M damped sinusoids, noise-robust variant of Prony's method):
// the mode with frequency closest to f_guess.
struct ModeFit {
    double freq_hz = 0, zeta = 0;
};
ModeFit matrixPencil(const std::vector<double>& x, double dt, int M, double f_guess) {
    const int n = static_cast<int>(x.size()), L = n / 3;
    Eigen::MatrixXd Y(n - L, L + 1);
    for (int i = 0; i < n - L; ++i)
        for (int j = 0; j <= L; ++j) Y(i, j) = x[i + j];
    Eigen::BDCSVD<Eigen::MatrixXd> svd(Y, Eigen::ComputeThinV);
    const Eigen::MatrixXd V = svd.matrixV().leftCols(M);
    const Eigen::MatrixXd V1 = V.topRows(L), V2 = V.bottomRows(L);
    const Eigen::MatrixXd P = V1.completeOrthogonalDecomposition().pseudoInverse() * V2;
    const Eigen::VectorXcd z = P.eigenvalues();
    ModeFit best;
    double err = 1e300;
    for (int i = 0; i < M; ++i) {
        const std::complex<double> s = std::log(z[i]) / dt;
        if (s.imag() <= 0) continue;
        const double f = s.imag() / (2 * kPi);
        if (std::abs(f - f_guess) < err) {
            err = std::abs(f - f_guess);
            best.freq_hz = f;
            best.zeta = -s.real() / std::abs(s);
        }
    }
    return best;
}

double firstFlapHz(const PropellerDefinition& p, double pitch075) {
    const BeamModel beam(discretiseBlade(p.blade, p.collectiveFor(pitch075)));
    for (const BladeMode& m : analyseModes(beam, p.omega, 6, p.blade.damping_ratio).modes)
        if (m.kind == "flap") return m.freq_hz;
    return 0;
}

SteadyState steady(const PropellerDefinition& p, BladeModel model, int n, double v, double rho, double pitch = kPitch) {
    SimSettings set;
    set.blades = model;
    if (model == BladeModel::Chain) set.n_segments = n;
    else set.n_modes = n;
    set.v = v;
    set.rho = rho;
    set.pitch_075 = pitch;
    PropellerSimulation sim(p, set);
    return sim.solveSteady();
}
}  // namespace

// The segments' mass properties, moved into the blade frame B and summed, are the blade's exact mass
// properties from the reference description (bladeMassProperties: Gauss quadrature between stations;
// parallel-axis theorem for the inertia).
TEST(ChainBlade, SegmentMassPropertiesSumToTheBlade) {
    const PropellerDefinition& p = reference();
    const double coll = p.collectiveFor(kPitch);
    const BladeMassProperties bp = bladeMassProperties(p.blade, coll);
    for (int N : {1, 7, 12}) {
        const ChainBladeData d = buildChainBlade(p.blade, p.aero, coll, N);
        double m = 0;
        Eigen::Vector3d mc = Eigen::Vector3d::Zero();
        Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
        for (const auto& sg : d.segments) {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(-sg.beta, Eigen::Vector3d::UnitX()).toRotationMatrix();  // R_BJ
            const Eigen::Vector3d o(sg.r_in, 0, 0), c = R * Eigen::Vector3d(sg.com[0], sg.com[1], sg.com[2]);
            Eigen::Matrix3d Io;  // about the joint, in B
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) Io(i, j) = sg.inertia[i][j];
            Io = R * Io * R.transpose();
            // shift from the joint o to the hub centre: I_0 = I_o + m (|o|^2 + 2 o.c) 1 - m (o c^T + c o^T + o o^T)
            I += Io + sg.mass * ((o.squaredNorm() + 2 * o.dot(c)) * Eigen::Matrix3d::Identity() -
                                 (o * c.transpose() + c * o.transpose() + o * o.transpose()));
            m += sg.mass;
            mc += sg.mass * (o + c);
        }
        EXPECT_NEAR(m, bp.mass, 1e-10 * bp.mass) << N;
        EXPECT_NEAR(mc[0], bp.first_moment, 1e-10 * bp.first_moment) << N;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(I(i, j), bp.inertia_B[i][j], 1e-9 * bp.inertia_B[2][2]) << N << " " << i << j;
        // strips: every strip on the segment containing its radius
        for (const auto& st : d.strips) {
            EXPECT_GE(st.geom.r, d.segments[st.segment].r_in);
            EXPECT_LE(st.geom.r, d.segments[st.segment].r_out);
        }
    }
}

// (1) Free vibration of the spinning chain blade in vacuum: released from the static deflection under a
// small tip flap force, the tip flap decays at the first flap frequency. Frequency from the time history
// (matrix pencil) vs the FE modal analysis at Omega (thesis' 25 elements), and its convergence in N.
TEST(ChainBlade, FirstFlapFrequencyMatchesFEAndConverges) {
    const PropellerDefinition& p = reference();
    const double f_fe = firstFlapHz(p, kPitch);
    ASSERT_NEAR(f_fe, 40.7, 0.2);  // the reference blade's design value (README)
    const double dt = 1e-4;
    std::vector<double> f;
    for (int N : {6, 12, 24}) {
        SimSettings set;
        set.blades = BladeModel::Chain;
        set.n_segments = N;
        set.rho = 0.0;
        set.pitch_075 = kPitch;
        // 1 N at the tip: ~1e-4 m, linear (the steady torsion of the centrifugal propeller moment is 8e-3 rad)
        const TipHistory th = chainFreeVibration(p, set, 1.0, 0.1, dt);
        std::vector<double> x;
        for (const auto& t : th.tip) x.push_back(t[0] - th.steady[0]);
        ASSERT_GT(std::abs(x[0]), 5e-5);
        const ModeFit fit = matrixPencil(x, dt, 8, f_fe);  // flap 1, flap 2, lag 1, torsion 1
        const double e = fit.freq_hz / f_fe - 1;
        std::printf("chain N = %2d: first flap %.3f Hz (FE %.3f Hz, %+.3f %%), damping ratio %.4f, %ld steps\n", N,
                    fit.freq_hz, f_fe, 100 * e, fit.zeta, th.steps);
        f.push_back(fit.freq_hz);
        if (N >= 12) {
            EXPECT_LT(std::abs(e), 0.01) << "N = " << N;
        }
        // structural damping: the modal damping matrix gives damping_ratio to the flap mode (vacuum)
        EXPECT_NEAR(fit.zeta, p.blade.damping_ratio, 0.1 * p.blade.damping_ratio) << "N = " << N;
    }
    // convergence: the chain's own sequence falls by ~4 per halving of h (O(h^2)); its Richardson limit
    // agrees with the converged FE (100 elements, Richardson in h^2 with 25) within 0.3 % (the chain has
    // no shear flexibility, which lowers the FE's flap frequency by ~0.1 %)
    const double ratio = (f[1] - f[0]) / (f[2] - f[1]);
    EXPECT_GT(ratio, 3.0);
    EXPECT_LT(ratio, 6.0);
    const double f_chain = f[2] + (f[2] - f[1]) / 3.0;
    PropellerDefinition fine = p;
    fine.blade.n_elements = 100;
    const double f100 = firstFlapHz(fine, kPitch), f_beam = f100 + (f100 - f_fe) / 15.0;
    std::printf("Richardson: chain %.3f Hz, FE %.3f Hz (%+.3f %%), ratio %.2f\n", f_chain, f_beam, 100 * (f_chain / f_beam - 1), ratio);
    EXPECT_NEAR(f_chain, f_beam, 0.003 * f_beam);
}

// (2) Steady tip deflection of the modal and the chain blade.
// The modal blade is linear and its steady deflection is the FE static solution projected on its modes:
// with 3 modes (flap 1, flap 2, lag 1 for this blade) it has no torsion at all, so the comparison uses
// 30 modes (converged: 30, 60 and 150 modes agree to 2e-4), i.e. the FE static solution. Tolerances:
//  * vacuum: only the centrifugal propeller moment loads the blade (pure torsion, no offsets): 1 %
//    (chain discretisation at N = 12 ~0.4 %, FE's element-midpoint section properties ~0.3 %);
//  * aerodynamic loading in the linear range (V_D, 40 deg, air at 1 % of sea-level density): 3 %
//    (chain N = 12 is 1.6 % more flexible than the converged chain under these distributed loads, the
//    converged chain 0.5 % more than the FE: measured with N = 12, 24, 48, 96).
//  * at sea level the same point is a heavy braking load (T = -6.1 kN, tip flap 2 cm, root flap
//    curvature ~0.2 /m): the chain's geometrically exact kinematics add the second-order bending-torsion
//    coupling (Hodges & Dowell 1974: torsion moment ~ (EI_lag - EI_flap) v'' w'' ~ M_lag M_flap / EI_flap,
//    ~40 N m at the root here, as large as the quarter-chord lift moment), which the linear modal blade
//    lacks; the extra twist raises the lift. Measured: chain - modal tip flap +2.4 % (1 % density),
//    +3.1 % (half), +5.3 % (sea level); with the torsion stiffened 100x in both models +2.8 % at sea level.
//    So at sea level the test checks the thrust to 3 % and that the tip-flap excess is that nonlinear
//    coupling (grows as rho^2 relative to the linear part, vanishes with stiff torsion).
TEST(ChainBlade, SteadyTipDeflectionMatchesModalBlade) {
    const PropellerDefinition& p = reference();
    {  // vacuum
        const SteadyState m = steady(p, BladeModel::Modal, 30, kV, 0.0);
        const SteadyState c = steady(p, BladeModel::Chain, 12, kV, 0.0);
        std::printf("vacuum: tip torsion modal %.5e chain %.5e rad (%+.2f %%)\n", m.tip[2], c.tip[2], 100 * (c.tip[2] / m.tip[2] - 1));
        EXPECT_GT(std::abs(m.tip[2]), 5e-3);
        EXPECT_NEAR(c.tip[2], m.tip[2], 0.01 * std::abs(m.tip[2]));
        EXPECT_NEAR(c.tip[0], 0.0, 1e-9);
        EXPECT_NEAR(c.torque, 0.0, 1e-6);
        EXPECT_LT(c.iterations, 10);
        const SteadyState m3 = steady(p, BladeModel::Modal, 3, kV, 0.0);
        std::printf("         modal with 3 modes: tip torsion %.3e rad\n", m3.tip[2]);
    }
    // relative chain - modal difference of the tip flap and lag at density rho
    auto compare = [&](const PropellerDefinition& pr, double rho, bool print) {
        const SteadyState m = steady(pr, BladeModel::Modal, 30, kV, rho);
        const SteadyState c = steady(pr, BladeModel::Chain, 12, kV, rho);
        const double ef = c.tip[0] / m.tip[0] - 1, el = c.tip[1] / m.tip[1] - 1, et = c.tip[2] / m.tip[2] - 1;
        if (print)
            std::printf("rho %.4f: T modal %.2f chain %.2f N (%+.2f %%); tip flap %.4e / %.4e m (%+.2f %%), lag %.4e / %.4e m "
                        "(%+.2f %%), torsion %.4e / %.4e rad (%+.2f %%)\n",
                        rho, m.thrust, c.thrust, 100 * (c.thrust / m.thrust - 1), m.tip[0], c.tip[0], 100 * ef, m.tip[1], c.tip[1],
                        100 * el, m.tip[2], c.tip[2], 100 * (c.tip[2] / m.tip[2] - 1));
        return std::array<double, 3>{ef, el, et};
    };
    const double rho0 = 1.255;
    const auto lin = compare(p, 0.01 * rho0, true);
    EXPECT_LT(std::abs(lin[0]), 0.03);
    EXPECT_LT(std::abs(lin[1]), 0.03);
    EXPECT_LT(std::abs(lin[2]), 0.01);
    // The nominal blade at sea level: the chain's tip flap exceeds the linear modal blade's by an amount
    // quadratic in the load (relative to the linear difference it grows ~ rho^2: the nonlinear torsion
    // moment ~ M_flap M_lag ~ rho^2, fed back through the lift ~ rho), and the excess (nearly) disappears
    // when the torsion is stiffened 100x in both models. The lag also carries the flap-lag bending
    // nonlinearity (with stiff torsion: +3.1 % at sea level vs +1.9 % linear); printed, not asserted.
    PropellerDefinition stiff = p;
    for (auto& st : stiff.blade.stations) st.stiffness[3][3] *= 100;
    const auto bend = compare(stiff, rho0, true);
    const auto half = compare(p, 0.5 * rho0, true);
    const auto full = compare(p, rho0, true);
    const double d_half = half[0] - lin[0], d_full = full[0] - lin[0];
    EXPECT_GT(d_full, 0.01);
    EXPECT_GT(d_full / d_half, 3.0);  // 4 for rho^2
    EXPECT_GT(d_full, 3 * (bend[0] - lin[0]));
    const SteadyState m = steady(p, BladeModel::Modal, 30, kV, rho0), c = steady(p, BladeModel::Chain, 12, kV, rho0);
    // thrust, an integral of the lift, is far less sensitive than the tip twist: 0.9 % (torque 2.8 %)
    EXPECT_NEAR(c.thrust, m.thrust, 0.03 * std::abs(m.thrust));
    std::printf("sea level: torque modal %.2f chain %.2f N m (%+.2f %%)\n", m.torque, c.torque, 100 * (c.torque / m.torque - 1));
    const SteadyState m3 = steady(p, BladeModel::Modal, 3, kV, rho0);
    std::printf("modal with 3 modes at sea level: T %.2f N (%+.2f %% vs 30 modes; no torsion mode among 3)\n", m3.thrust,
                100 * (m3.thrust / m.thrust - 1));
}

// (3) Hub loads under the SPEC §4 hub pulse (theta, 5e-4 rad, raised cosine of width 1/30 s) at V_D,
// 40 deg, sea level: the transfer functions H = dF(f) / dtheta(f) of Fz and My below 30 Hz (the TM band),
// from the DFT of the load change over the record, compared as max_f |H - H_chain| / max_f |H_chain|.
// The record is 0.25 s (7.5 pulse widths): in air the blade responses are aerodynamically damped and the
// loads have decayed to < 0.1 % of their peak by 0.2 s, so truncation affects both models alike.
// Findings that set what is asserted:
//  * the elastic blade changes H by ~50 % against rigid blades (checked: the comparison is not trivial);
//  * modal with 3 modes (flap 1, flap 2, lag 1 of this blade) vs chain: My 2.5 %, Fz 7 %. The 4th FE mode
//    is torsion (272 Hz); without it the modal blade cannot twist under the quarter-chord lift moment
//    (steady: -9 % thrust, test 2), and Fz, which comes from the in-plane (drag and lift-tilt) strip
//    forces, is the most sensitive to the twist. With 6 modes (torsion 1 included): Fz 2.9 %, My 2.0 %.
//  * the remainder is model form, not discretisation: chain 12 vs 24 segments differ by 0.3 % (Fz) and
//    0.5 % (My); modal 6, 12 and 20 modes all lie 2.5 % (Fz) / 2.1-2.6 % (My) from chain 24. It is the
//    bending-torsion coupling about the heavily deflected steady state (T = -6.1 kN, tip flap 2 cm),
//    which only the geometrically exact chain has (test 2). Tolerance 3 %, as test 2 in the linear range.
TEST(ChainBlade, HubPulseLoadsMatchModalBlade) {
    const PropellerDefinition& p = reference();
    const double T = 1.0 / 30, A = 5e-4, dt = T / 40, t_end = 0.25;
    const HubMotion pulse = HubMotion::raisedCosine(4, A, T);
    auto run = [&](BladeModel model, int n) {
        SimSettings set;
        set.blades = model;
        if (model == BladeModel::Chain) set.n_segments = n;
        else set.n_modes = n;
        set.v = kV;
        set.rho = 1.255;
        set.pitch_075 = kPitch;
        PropellerSimulation sim(p, set);
        const SteadyState ss = sim.solveSteady();
        std::vector<HubLoadSample> h = sim.simulate(pulse, t_end, dt);
        for (auto& smp : h)
            for (int j = 0; j < 6; ++j) smp.load[j] -= ss.load[j];
        return h;
    };
    const auto chain = run(BladeModel::Chain, 12);
    // DFT at f = 0, 2.5, ..., 30 Hz (rectangle rule on the samples; the same for every model)
    auto H = [&](const std::vector<HubLoadSample>& h, int j) {
        std::vector<std::complex<double>> out;
        for (double f = 0; f <= 30.0 + 1e-9; f += 2.5) {
            std::complex<double> num = 0, den = 0;
            for (const auto& smp : h) {
                const std::complex<double> e = std::exp(std::complex<double>(0, -2 * kPi * f * smp.t));
                double q[6], qd[6], qdd[6];
                pulse.eval(smp.t, q, qd, qdd);
                num += smp.load[j] * e;
                den += q[4] * e;
            }
            out.push_back(num / den);
        }
        return out;
    };
    auto diff = [&](const std::vector<HubLoadSample>& h, int j) {
        const auto a = H(h, j), b = H(chain, j);
        double d = 0, m = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            d = std::max(d, std::abs(a[i] - b[i]));
            m = std::max(m, std::abs(b[i]));
        }
        return d / m;
    };
    const auto modal3 = run(BladeModel::Modal, 3), modal6 = run(BladeModel::Modal, 6), rigid = run(BladeModel::Rigid, 0);
    for (int j : {2, 4}) {
        const double e3 = diff(modal3, j), e6 = diff(modal6, j), er = diff(rigid, j);
        std::printf("%s: modal(3) vs chain(12) %.2f %%, modal(6) %.2f %%, rigid %.1f %%\n", kLoadNames[j], 100 * e3, 100 * e6, 100 * er);
        EXPECT_GT(er, 0.3);            // elasticity matters
        EXPECT_LT(e6, 0.03) << kLoadNames[j];
        if (j == 4) {
            EXPECT_LT(e3, 0.03);  // My: the 3-mode blade suffices
        } else {
            EXPECT_GT(e3, 2 * e6);  // Fz: the 3-mode blade lacks the torsion mode (see above)
        }
    }
}

// (4) Rigid limit: with k_scale = 1e4 the chain's steady loads are the rigid blades'.
TEST(ChainBlade, StiffChainGivesRigidThrust) {
    PropellerDefinition p = reference();
    p.blade.k_scale = 1e4;
    for (double pitch : {30.0, 40.0, 50.0}) {
        const SteadyState r = steady(p, BladeModel::Rigid, 0, kV, 1.255, pitch * kDegToRad);
        const SteadyState c = steady(p, BladeModel::Chain, 12, kV, 1.255, pitch * kDegToRad);
        std::printf("pitch %.0f deg: thrust rigid %.3f chain %.3f N (%+.1e), torque rigid %.3f chain %.3f N m\n", pitch, r.thrust,
                    c.thrust, c.thrust / r.thrust - 1, r.torque, c.torque);
        EXPECT_NEAR(c.thrust, r.thrust, 1e-3 * std::abs(r.thrust)) << pitch;
        EXPECT_NEAR(c.torque, r.torque, 1e-3 * std::abs(r.torque)) << pitch;
        EXPECT_LT(std::abs(c.tip[0]), 1e-4);
    }
}

// (B1) The isolated chain blade at its steady state (SteadyState::blade_state_matrix, README "Blade-alone
// stability"): in vacuum its eigenvalues are the spinning chain's modes, so the first flap root has the FE's
// rotating first flap frequency (the chain converged to ~0.1 % at N = 12, test (1)) and the damping ratio the
// chain's modal damping gives every vacuum mode (prepareChainDamping: the blade's damping_ratio).
TEST(ChainBlade, BladeAloneStateMatrixInVacuumHasTheFeFlapFrequencyAndTheModalDamping) {
    const PropellerDefinition& p = reference();
    SimSettings set;
    set.blades = BladeModel::Chain;
    set.n_segments = 12;
    set.rho = 0.0;
    set.pitch_075 = kPitch;
    const TrimPoint tp = steadyAtPitch(p, set, kV, kPitch);
    const int n2 = 2 * 3 * 12;
    ASSERT_EQ(tp.steady.blade_state_matrix.size(), std::size_t(n2 * n2));
    Eigen::MatrixXd A(n2, n2);
    for (int i = 0; i < n2; ++i)
        for (int j = 0; j < n2; ++j) A(i, j) = tp.steady.blade_state_matrix[i * n2 + j];
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    const double f_fe = firstFlapHz(p, kPitch);
    std::complex<double> best(0, 0);
    for (int i = 0; i < ev.size(); ++i)
        if (ev(i).imag() > 0 && std::abs(ev(i).imag() / (2 * kPi) - f_fe) < std::abs(best.imag() / (2 * kPi) - f_fe)) best = ev(i);
    const double f = std::abs(best) / (2 * kPi), zeta = -best.real() / std::abs(best);
    std::printf("chain blade alone in vacuum: first flap %.4f Hz (FE %.4f Hz), zeta %.5f (modal damping %.5f)\n", f, f_fe, zeta,
                p.blade.damping_ratio);
    EXPECT_NEAR(f / f_fe, 1.0, 0.005);
    EXPECT_NEAR(zeta, p.blade.damping_ratio, 0.05 * p.blade.damping_ratio);
    EXPECT_TRUE(tp.blade.computed);
    EXPECT_TRUE(tp.blade.stable) << tp.blade.kind << " " << tp.blade.max_real_1_s;
    EXPECT_LT(tp.blade.max_real_1_s, 0.0);
}

// (B2) The quarter-stiffness blade (k_scale 0.25) flutters on its own at the windmilling trim in air, as the modal
// blade with torsion (six modes) does: the chain has torsion by construction. Two independent blade models (the
// rotating FE's modes vs rigid segments on joints in Simbody) must agree on the instability and its frequency;
// the nominal chain blade is stable there.
TEST(ChainBlade, SoftChainBladeFluttersOnItsOwnAsTheModalBladeWithTorsion) {
    PropellerDefinition soft = reference();
    soft.blade.k_scale = 0.25;
    SimSettings chain;
    chain.blades = BladeModel::Chain;
    chain.n_segments = 12;
    chain.rho = soft.operating.rho;
    SimSettings modal = chain;
    modal.blades = BladeModel::Modal;
    modal.n_modes = 6;
    const TrimPoint c = trimPropeller(soft, chain, TrimLaw::Windmill, soft.operating, 80.0);
    const TrimPoint m = trimPropeller(soft, modal, TrimLaw::Windmill, soft.operating, 80.0);
    std::printf("k_scale 0.25 at 80 m/s, blade alone: chain %s %.2f Hz (%.4g 1/s), modal 6 modes %s %.2f Hz (%.4g 1/s)\n",
                c.blade.kind.c_str(), c.blade.freq_hz, c.blade.max_real_1_s, m.blade.kind.c_str(), m.blade.freq_hz,
                m.blade.max_real_1_s);
    ASSERT_TRUE(c.blade.computed);
    EXPECT_EQ(c.blade.kind, "flutter");
    EXPECT_EQ(m.blade.kind, "flutter");
    EXPECT_NEAR(c.blade.freq_hz / m.blade.freq_hz, 1.0, 0.05);
    const TrimPoint nominal = trimPropeller(reference(), chain, TrimLaw::Windmill, reference().operating, 80.0);
    EXPECT_TRUE(nominal.blade.stable) << nominal.blade.kind << " " << nominal.blade.max_real_1_s;
}

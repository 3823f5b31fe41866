// The linear method of the TM (identify::TmMethod::Linear): the Simbody propeller linearised about its steady state
// (sim::PropellerSimulation::linearize) and its transfer function evaluated in the frequency domain
// (identify::evaluateLinearTm). Checks against closed forms (a harmonic system built by hand; the rigid rotor in
// vacuum, thesis Eqs. 2.17 and 4.1), against Whirl's quasi-static tilt stiffness, against the pulse method as its
// discretisation is refined (an independent method converging to it), and the multiblade argument itself: N >= 3
// blades give time-invariant hub loads, 2 blades do not (thesis §2.3.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <complex>

#include <Eigen/Dense>

#include "reference_propeller.hpp"
#include "whirl/identify/identify.hpp"

using namespace whirl;
using namespace whirl::identify;
using cd = std::complex<double>;

namespace {
const propeller::PropellerDefinition& reference() { return whirl::test::referencePropeller(); }

// largest |a - b| over 0..30 Hz and the six rows of column j, relative to the largest |b| of the column

sim::PeriodicLinearization emptyLinearization(int nx, double omega) {
    constexpr int nh = 2 * sim::PeriodicLinearization::kMaxHarmonic + 1;
    sim::PeriodicLinearization L;
    L.nx = nx;
    L.omega = omega;
    L.A.assign(static_cast<std::size_t>(nx) * nx, 0.0);
    for (int i = 0; i < 3; ++i) {
        L.B[i].assign(nh, std::vector<cd>(static_cast<std::size_t>(nx) * 6, 0.0));
        L.D[i].assign(nh, std::vector<cd>(36, 0.0));
    }
    L.C.assign(nh, std::vector<cd>(static_cast<std::size_t>(6) * nx, 0.0));
    return L;
}
}  // namespace

// A system built by hand, with every term of the formula: an oscillator (states 0, 1) driven by q'' of DOF 1 through
// the constant harmonic, a first-order state (2) driven by q of DOF 4 at +1/rev and observed at -1/rev (so it responds
// at w + Omega and is seen back at w), and D terms in q, q', q''. Closed form:
//   H(1,1) = c0 (i w - A_osc)^-1 b0 (-w^2) + d1 i w,   H(2,4) = c (i (w + Omega) - a)^-1 b + dq - da w^2.
// A second 1/rev output (C_{+1}) is seen at w + 2 Omega only: it is the periodic remainder, exactly |c2 b / (i(w+Omega) - a)|
// relative to the largest |H(2, 4)| (its column's largest entry).
TEST(LinearTm, HarmonicTransferFunctionOfAKnownSystem) {
    const double Om = 2 * M_PI * 5.0, w0 = 2 * M_PI * 12.0, zeta = 0.03, a = -7.0;
    sim::PeriodicLinearization L = emptyLinearization(3, Om);
    constexpr int H = sim::PeriodicLinearization::kMaxHarmonic;
    auto A = [&](int i, int j) -> double& { return L.A[static_cast<std::size_t>(i) * 3 + j]; };
    A(0, 1) = 1;
    A(1, 0) = -w0 * w0;
    A(1, 1) = -2 * zeta * w0;
    A(2, 2) = a;
    const double b0 = 3.0, c0 = 40.0, d1 = 0.7, b = 2.0, c = 5.0, dq = 11.0, da = 0.3, c2 = 0.5;
    L.B[2][H][1 * 6 + 1] = b0;    // state 1 <- q''_1, constant
    L.C[H][1 * 3 + 0] = c0;       // Fy <- state 0
    L.D[1][H][1 * 6 + 1] = d1;    // Fy <- q'_1
    L.B[0][H + 1][2 * 6 + 4] = b;  // state 2 <- q_4 e^{+i Omega t}
    L.C[H - 1][2 * 3 + 2] = c;     // Fz <- state 2 e^{-i Omega t}
    L.C[H + 1][3 * 3 + 2] = c2;    // Mx <- state 2 e^{+i Omega t}: seen at w + 2 Omega
    L.D[0][H][2 * 6 + 4] = dq;
    L.D[2][H][2 * 6 + 4] = da;
    std::vector<double> f;
    for (int k = 0; k <= 60; ++k) f.push_back(0.5 * k);
    const LinearTm t = evaluateLinearTm(L, f);
    double hmax = 0, rmax = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double w = 2 * M_PI * f[k];
        const cd s(0, w);
        const cd h11 = c0 * b0 * (-w * w) / (s * s + 2 * zeta * w0 * s + w0 * w0) + d1 * s;
        const cd h24 = c * b / (cd(0, w + Om) - a) + dq - da * w * w;
        EXPECT_LT(std::abs(t.H[(k * 6 + 1) * 6 + 1] - h11), 1e-12 * (1 + std::abs(h11))) << f[k];
        EXPECT_LT(std::abs(t.H[(k * 6 + 2) * 6 + 4] - h24), 1e-12 * (1 + std::abs(h24))) << f[k];
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                if (!((i == 1 && j == 1) || (i == 2 && j == 4))) {
                    EXPECT_EQ(t.H[(k * 6 + i) * 6 + j], cd(0)) << i << j;
                }
        hmax = std::max(hmax, std::abs(h24));  // the remainder's column (theta): relative to that column's largest entry
        rmax = std::max(rmax, std::abs(c2 * b / (cd(0, w + Om) - a)));
    }
    EXPECT_NEAR(t.periodic_remainder, rmax / hmax, 1e-12);
}

// Rigid blades in vacuum: H = M w^2 on the translations, the roll and the tilts, the gyroscopic -/+ i w s Omega I_p between
// theta and psi (thesis Eqs. 4.1, 2.17), both rotation senses. The pulse method meets this within 1e-4 (aliasing of
// the pulse's acceleration, tests/test_identify.cpp); the linear method has no pulse: within 1e-8.
TEST(LinearTm, RigidRotorInVacuumIsInertiaPlusGyroscopic) {
    for (RotationSense sense : {RotationSense::MinusX, RotationSense::PlusX}) {
        propeller::PropellerDefinition p = reference();
        p.rotation = sense;
        IdentifySettings set;
        set.method = TmMethod::Linear;
        set.sim.blades = sim::BladeModel::Rigid;
        set.sim.rho = 0.0;
        set.all_dofs = true;
        const double pitch = 30 * kDegToRad;
        const PointTM tm = identifyPoint(p, set, 50.0, pitch);
        const whirl::test::RigidProps rp = whirl::test::rigidProps(p, pitch);
        const double m = rp.m, Ip = rp.I(0, 0), It = rp.I(1, 1), s = rotationSign(sense), Om = p.omega;
        EXPECT_EQ(tm.linear_states, 0) << "rigid quasi-steady blades have no states";
        double err = 0;
        for (std::size_t k = 1; k < tm.freq.size(); ++k) {
            const double w = 2 * kPi * tm.freq[k];
            Eigen::Matrix<cd, 6, 6> A = Eigen::Matrix<cd, 6, 6>::Zero();
            A(0, 0) = A(1, 1) = A(2, 2) = m * w * w;
            A(3, 3) = Ip * w * w;  // the spin is prescribed relative to the carrier: a hub roll turns the rotor with it
            A(4, 4) = A(5, 5) = It * w * w;
            A(4, 5) = cd(0, -w * s * Om * Ip);
            A(5, 4) = cd(0, w * s * Om * Ip);
            const double scale = std::max({It * w * w, w * Om * Ip, m * w * w});
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) err = std::max(err, std::abs(tm.at(k, i, j) - A(i, j)) / scale);
        }
        EXPECT_LT(err, 1e-8) << toString(sense);
        EXPECT_LT(tm.mirror_error, 1e-8) << "axisymmetric: the z and psi columns are the turned y and theta columns";
        EXPECT_LT(tm.periodic_remainder, 1e-8);
    }
}

// Rigid blades with quasi-steady strips have no states: H(w) = K + i w C - w^2 M exactly, a quadratic in w, and its
// zero-frequency value is the quasi-static tilt stiffness of the frozen rotor (calcFrozenStaticLoads: the hub held
// tilted, averaged over a blade passage; a different computation with the same model), which the pulse method meets
// within 0.5 % (tests/test_identify.cpp) and the linear method to round-off.
TEST(LinearTm, RigidQuasiSteadyBladesAreAQuadraticInOmegaWithTheQuasiStaticLimit) {
    IdentifySettings set;
    set.method = TmMethod::Linear;
    set.sim.blades = sim::BladeModel::Rigid;
    set.sim.rho = 1.255;
    const PointTM tm = identifyPoint(reference(), set, 142.0, 40 * kDegToRad);
    ASSERT_GE(tm.low_frequency_error, 0.0);
    EXPECT_LT(tm.low_frequency_error, 1e-6);
    // K, C, M per entry from the bins 0, 1, 2, then every other bin predicted
    const double w1 = 2 * kPi * tm.freq[1], w2 = 2 * kPi * tm.freq[2];
    double err = 0, big = 0;
    for (int i = 0; i < 6; ++i)
        for (int j : {1, 2, 4, 5}) {
            const cd K = tm.at(0, i, j);
            // H1 = K + i w1 C - w1^2 M, H2 = K + i w2 C - w2^2 M (C, M complex: any entry)
            const cd r1 = tm.at(1, i, j) - K, r2 = tm.at(2, i, j) - K;
            const cd det = cd(0, w1) * (-w2 * w2) - cd(0, w2) * (-w1 * w1);
            const cd C = (r1 * (-w2 * w2) - r2 * (-w1 * w1)) / det, M = (cd(0, w1) * r2 - cd(0, w2) * r1) / det;
            for (std::size_t k = 0; k < tm.freq.size(); ++k) {
                const double w = 2 * kPi * tm.freq[k];
                err = std::max(err, std::abs(tm.at(k, i, j) - (K + cd(0, w) * C - w * w * M)));
                big = std::max(big, std::abs(tm.at(k, i, j)));
            }
        }
    EXPECT_LT(err / big, 1e-9);
}

// The pulse method converges to the linear TM: its two errors are the sampling of the pulse (the DFT of the
// sampled acceleration, O(dt^2)) and the non-linearity of the response (O(amplitude)). At the default pulse both
// columns lie within 3e-4 of the linear TM; with 8x the samples per width and a fifth of the amplitude (and the
// integrator tightened so it does not limit) the distance falls by more than 4x, below 1e-4. The pulse identification's
// cross-check (IdentifySettings::cross_check) reports the same distance.
TEST(LinearTm, PulseTmConvergesToTheLinearTm) {
    IdentifySettings set;
    set.sim.blades = sim::BladeModel::Modal;
    set.sim.n_modes = 3;
    set.threads = 1;
    const double V = 142.0, pitch = 41 * kDegToRad;
    IdentifySettings lin = set;
    lin.method = TmMethod::Linear;
    const PointTM L = identifyPoint(reference(), lin, V, pitch);
    IdentifySettings checked = set;
    checked.cross_check = true;  // the pulse identification's own cross-check against the linear method
    const PointTM P0 = identifyPoint(reference(), checked, V, pitch);
    IdentifySettings fine = set;
    fine.pulse.samples_per_width = 400;
    fine.pulse.amplitude = 1e-4;
    fine.sim.accuracy = 1e-8;
    const PointTM P1 = identifyPoint(reference(), fine, V, pitch);
    for (int j : {1, 4}) {
        const double d0 = tmColumnDeviation(P0, L, j), d1 = tmColumnDeviation(P1, L, j);
        std::printf("column %s: default pulse %.2e, refined pulse %.2e from the linear TM\n", kDofNames[j], d0, d1);
        EXPECT_LT(d0, 3e-4) << kDofNames[j];
        EXPECT_LT(d1, 1e-4) << kDofNames[j];
        EXPECT_LT(d1, d0 / 4) << kDofNames[j];
    }
    // the cross-check reports the largest of these deviations over the identified columns (y, theta, mirrored z, psi)
    double dmax = 0;
    for (int j : {1, 2, 4, 5}) dmax = std::max(dmax, tmColumnDeviation(P0, L, j));
    EXPECT_NEAR(P0.linear_deviation, dmax, 1e-12 * dmax);
    EXPECT_EQ(P1.linear_deviation, -1.0) << "not asked for";
    EXPECT_EQ(L.linear_states, 2 * 3 * reference().n_blades);
    EXPECT_TRUE(std::isnan(L.end_residual)) << "no record, no end residual";
}

// The propeller turning the other way (plus_x, simulated as the mirror image: the hub motion mirrored on input, the
// loads on output) with modal blades and the lag states of the unsteady lift: linear and pulse TMs agree as for
// minus_x (the pulse's own error, ~3e-4 of a column's maximum).
TEST(LinearTm, PlusXRotorWithLagStatesAgreesWithThePulseTm) {
    propeller::PropellerDefinition p = reference();
    p.rotation = RotationSense::PlusX;
    IdentifySettings set;
    set.sim.blades = sim::BladeModel::Modal;
    set.sim.n_modes = 3;
    set.sim.unsteady_lift = true;
    set.pulse.record_widths = 26;
    set.threads = 1;
    const PointTM P = identifyPoint(p, set, 142.0, 41 * kDegToRad);
    set.method = TmMethod::Linear;
    const PointTM L = identifyPoint(p, set, 142.0, 41 * kDegToRad);
    EXPECT_EQ(L.linear_states, (2 * 3 + 2 * p.aero.n_strips) * p.n_blades);
    for (int j : {1, 4}) {
        const double d = tmColumnDeviation(P, L, j);
        std::printf("plus_x, unsteady lift, column %s: pulse vs linear %.2e\n", kDofNames[j], d);
        EXPECT_LT(d, 1e-3) << kDofNames[j];
    }
    EXPECT_LT(L.periodic_remainder, 1e-5);
}

// The multiblade argument: with N >= 3 identical blades the products of the 1/rev coefficients cancel in the sum over
// the blades and the hub loads are time-invariant (remainder at round-off); with 2 blades they do not (thesis §2.3.2:
// such a rotor has no TM, and identifyPoint refuses it).
TEST(LinearTm, TwoBladedRotorIsPeriodicThreeBladedIsNot) {
    for (int n : {2, 3}) {
        propeller::PropellerDefinition p = reference();
        p.n_blades = n;
        sim::SimSettings s = identificationSimDefaults();
        s.blades = sim::BladeModel::Modal;
        s.n_modes = 3;
        s.v = 100.0;
        s.pitch_075 = 35 * kDegToRad;
        s.rho = 1.255;
        sim::PropellerSimulation ps(p, s);
        const sim::PeriodicLinearization L = ps.linearize();
        EXPECT_EQ(L.nx, 2 * 3 * n);
        EXPECT_LT(L.a_variation, 1e-9) << "each blade's states live in its own rotating frame: A is constant";
        IdentifySettings set;
        const LinearTm t = evaluateLinearTm(L, tmFrequencies(set.pulse));
        if (n == 2) {
            EXPECT_GT(t.periodic_remainder, 0.05) << "2 blades: the hub loads are periodic";
        } else {
            EXPECT_LT(t.periodic_remainder, 1e-5) << "3 blades: time-invariant";
        }
    }
}

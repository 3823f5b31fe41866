// Rotating uniform cantilever: centrifugal stiffening, spin softening, propeller moment, Coriolis.
// Reference table: Wright, A.D., Smith, C.E., Thresher, R.W., Wang, J.L.C., "Vibration modes of
// centrifugally stiffened beams", J. Appl. Mech. 49 (1982) 197-202 (flap frequencies of a uniform
// cantilever, zero hub radius, Omega_bar = 0..12), reproduced in Bir, G., "Blades and Towers Modal
// Analysis Code (BModes)", AIAA 2009-1035, Table 3a. Values below to 6 digits, recomputed by a
// Frobenius series (tests/reference/rotating_beam.py; they agree with the published table to its last digit).
#include <gtest/gtest.h>

#include <cmath>

#include "beam_test_util.hpp"

using namespace whirl;
using namespace whirl::test;

namespace {
// omega_bar of flap modes 1, 2 for Omega_bar = 0..12
const double kWright[13][2] = {{3.516015, 22.034492}, {3.681647, 22.181011}, {4.137320, 22.614922}, {4.797279, 23.320264},
                               {5.585001, 24.273349}, {6.449545, 25.446080}, {7.360373, 26.809082}, {8.299637, 28.334083},
                               {9.256838, 29.995382}, {10.225686, 31.770514}, {11.202328, 33.640366}, {12.184338, 35.588965},
                               {13.170150, 37.603112}};

std::vector<double> freqsOfKind(const sim::ModalAnalysis& ma, const std::string& kind) {
    std::vector<double> out;
    for (const auto& m : ma.modes)
        if (m.kind == kind) out.push_back(2 * kPi * m.freq_hz);
    return out;
}

const propeller::BladeDefinition& cantilever() {
    static const propeller::BladeDefinition b = propeller::loadModelFile(WHIRL_SOURCE_DIR "/models/examples/uniform_cantilever.yaml").blade;
    return b;
}
}  // namespace

TEST(RotatingCantilever, FlapFrequenciesMatchWrightTable) {
    // models/examples/uniform_cantilever.yaml: L = 1, EI = 1, m = 1 -> rad/s == non-dimensional.
    // EI_flap == EI_lag: flap and lag are told apart by their kinetic energy (lag lies below flap).
    const sim::BeamModel beam(sim::discretiseBlade(cantilever(), 0.0));
    for (int ob = 1; ob <= 12; ++ob) {
        const sim::ModalAnalysis ma = sim::analyseModes(beam, ob, 8, 0.0);
        const auto flap = freqsOfKind(ma, "flap");
        const auto lag = freqsOfKind(ma, "lag");
        ASSERT_GE(flap.size(), 2u);
        ASSERT_GE(lag.size(), 2u);
        for (int k = 0; k < 2; ++k) {
            // issue requirement: within 0.5 %; the element achieves better than 1e-4
            EXPECT_NEAR(flap[k] / kWright[ob][k] - 1, 0.0, 1e-4) << "Omega_bar " << ob << " flap mode " << k + 1;
            // spin softening of the in-plane (lag) bending: omega_lag^2 = omega_flap^2 - Omega^2 exactly for a
            // uniform Euler-Bernoulli beam with zero hub radius (the lag equation has the extra -m Omega^2 v).
            // The model also has the Coriolis coupling of lag with the radial motion (EA = 1e6 here), which
            // lowers lag 1 by ~ (2 Omega / omega_axial)^2 ~ 2e-4 at Omega_bar = 12 (omega_axial = pi/2 sqrt(EA/m));
            // hence 5e-4 for lag (CoriolisCouplesLagAndAxial checks the relation to 1e-4 with EA -> infinity).
            const double lag_ref = std::sqrt(kWright[ob][k] * kWright[ob][k] - ob * ob);
            EXPECT_NEAR(lag[k] / lag_ref - 1, 0.0, 5e-4) << "Omega_bar " << ob << " lag mode " << k + 1;
            EXPECT_LE(lag[k], lag_ref * (1 + 1e-5)) << "Coriolis coupling can only lower lag 1";
        }
    }
}

TEST(RotatingCantilever, GyroscopicSystemIsConservative) {
    // Without structural damping the rotating blade (Coriolis skew, stiffness symmetric) has purely
    // imaginary eigenvalues: energy is conserved in the rotating frame.
    const sim::BeamModel beam(sim::discretiseBlade(cantilever(), 0.0));
    const Eigen::MatrixXd G = beam.coriolis(10.0), K = beam.stiffness(10.0);
    EXPECT_LT((G + G.transpose()).norm(), 1e-12 * G.norm());
    EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
    const sim::ModalAnalysis ma = sim::analyseModes(beam, 10.0, 10, 0.0);
    for (const auto& m : ma.modes) EXPECT_LT(std::abs(m.damping_ratio), 1e-7) << m.freq_hz;
    // with 2 % modal damping every mode shows ~2 %
    const sim::ModalAnalysis md = sim::analyseModes(beam, 10.0, 6, 0.02);
    for (const auto& m : md.modes) EXPECT_NEAR(m.damping_ratio, 0.02, 2e-3) << m.freq_hz;
}

TEST(RotatingCantilever, HubRadiusStiffensMore) {
    // Southwell form omega^2 = omega_0^2 + K_s Omega^2: with a hub offset R0 the tension is larger and
    // K_s grows: K_s(R0/L = 0.2) = K_s(0) + 0.2 * (extra term); for the first flap mode at Omega_bar = 12 the
    // reference, computed by tests/reference/rotating_beam.py (Frobenius series in 60-digit arithmetic, cross-checked
    // by Rayleigh-Ritz; no published table found for R0/L = 0.2), gives 14.723581 vs 13.170150 for R0 = 0.
    UniformSection s;  // as the cantilever example
    const sim::BeamModel beam = uniformBeam(0.2, 1.0, 25, s);
    const auto flap = freqsOfKind(sim::analyseModes(beam, 12.0, 8, 0.0), "flap");
    EXPECT_NEAR(flap[0] / 14.723581 - 1, 0.0, 1e-4);
}

TEST(RotatingCantilever, TorsionPropellerMoment) {
    // Thin-plate section (i_flap << i_lag): the centrifugal "propeller moment" adds a uniform torsional
    // stiffness Omega^2 (i_lag - i_flap) cos(2 beta) per length, so for a uniform blade every torsion mode
    // obeys omega^2 = omega_0^2 + Omega^2 (i_lag - i_flap) cos(2 beta) / (i_lag + i_flap)
    // (e.g. Bielawa, Rotary Wing Structural Dynamics and Aeroelasticity, 2006, §5; Hodges & Dowell 1974).
    UniformSection s;
    s.EI_flap = 1e3;  // bending far above torsion
    s.EI_lag = 1e4;
    s.GJ = 1.0;
    s.i_lag = 0.01;
    s.i_flap = 1e-4;
    s.GA_flap = s.GA_lag = s.EA = 1e7;
    const double J = s.i_lag + s.i_flap;
    const double w0 = kPi / 2 * std::sqrt(s.GJ / J);  // first torsion, L = 1
    for (double beta_deg : {0.0, 30.0}) {
        const sim::BeamModel beam = uniformBeam(0.0, 1.0, 30, s, beta_deg * kDegToRad);
        const double Om = 12.0;
        const auto t0 = freqsOfKind(sim::analyseModes(beam, 0.0, 4, 0.0), "torsion");
        const auto t1 = freqsOfKind(sim::analyseModes(beam, Om, 4, 0.0), "torsion");
        ASSERT_FALSE(t0.empty());
        ASSERT_FALSE(t1.empty());
        // linear torsion interpolation: frequency error (k h)^2 / 24 = 1.1e-4 for k = pi/2, h = 1/30
        EXPECT_NEAR(t0[0] / w0 - 1, 0.0, 1.5e-4);
        EXPECT_GT(t0[0], w0);
        // The propeller-moment term has the shape of the torsional mass matrix, so without Coriolis the FE
        // eigenvalue shifts by exactly Omega^2 (i_lag - i_flap) cos(2 beta) / J.
        const double shift = Om * Om * (s.i_lag - s.i_flap) * std::cos(2 * beta_deg * kDegToRad) / J;
        const Eigen::VectorXd wr = sim::realModes(beam, Om, 6).omega_n;  // no Coriolis
        Eigen::Index it;
        (wr.array() - t1[0]).abs().minCoeff(&it);
        EXPECT_NEAR((wr[it] * wr[it] - t0[0] * t0[0]) / shift - 1, 0.0, 1e-6) << "beta " << beta_deg;
        // With Coriolis: at beta = 0 torsion moves points only along e3 (parallel to Omega), no Coriolis force;
        // at beta != 0 the in-plane velocity of the twisting section gives radial Coriolis forces whose moment
        // couples torsion with lag bending (a small, physical shift, here 2.6e-4).
        const double tol = beta_deg == 0.0 ? 1e-6 : 1e-3;
        EXPECT_NEAR((t1[0] * t1[0] - t0[0] * t0[0]) / shift - 1, 0.0, tol) << "beta " << beta_deg;
    }
}

TEST(RotatingCantilever, CoriolisCouplesLagAndAxial) {
    // The Coriolis force 2 Omega x u' couples in-plane (lag) and radial motion. With a soft EA the lag
    // frequency moves; with EA -> infinity it tends to the uncoupled value sqrt(w_flap^2 - Omega^2).
    // Checked against the same model with the Coriolis matrix removed (independent real eigenproblem).
    UniformSection s;
    s.EA = 400.0;
    const sim::BeamModel beam = uniformBeam(0.0, 1.0, 25, s);
    const double Om = 8.0;
    const double with = freqsOfKind(sim::analyseModes(beam, Om, 8, 0.0), "lag")[0];
    const double without = sim::realModes(beam, Om, 8).omega_n.minCoeff();  // lowest = lag 1 (no Coriolis)
    EXPECT_LT(with, without * (1 - 1e-3)) << "Coriolis coupling with the axial motion lowers lag 1";
    s.EA = 1e8;
    const sim::BeamModel stiff = uniformBeam(0.0, 1.0, 25, s);
    const double lag_stiff = freqsOfKind(sim::analyseModes(stiff, Om, 8, 0.0), "lag")[0];
    EXPECT_NEAR(lag_stiff / std::sqrt(kWright[8][0] * kWright[8][0] - Om * Om) - 1, 0.0, 1e-4);
}

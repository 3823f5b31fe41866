// Identification quality (issue 4): the identified TM of the modal blade in air does not depend on the pulse
// amplitude (linearity), on the sampling/integration step, on the pulse shape and width, or on mirroring (z, psi
// columns from y, theta).
#include <gtest/gtest.h>

#include <cmath>

#include "reference_propeller.hpp"
#include "whirl/identify/identify.hpp"

using namespace whirl;
using namespace whirl::identify;

namespace {
// largest deviation of column j below f_max, relative to that column's largest entry
double columnError(const PointTM& a, const PointTM& b, int j, double f_max) {
    double num = 0, den = 0;
    for (std::size_t k = 1; k < a.freq.size() && a.freq[k] <= f_max; ++k)
        for (int i = 0; i < 6; ++i) {
            num = std::max(num, std::abs(a.at(k, i, j) - b.at(k, i, j)));
            den = std::max(den, std::abs(b.at(k, i, j)));
        }
    return num / den;
}
IdentifySettings modalInAir() {
    IdentifySettings s;
    s.sim.blades = sim::BladeModel::Modal;
    s.sim.n_modes = 3;
    s.pulse.record_widths = 26;  // 0.87 s: the blade responses have died out well before (end residual checked)
    return s;
}
}  // namespace

TEST(IdentifyQuality, LinearStepIndependentAndMirrorConsistent) {
    const propeller::PropellerDefinition& p = whirl::test::referencePropeller();
    const double V = 142.0, pitch = 41 * kDegToRad;
    IdentifySettings base = modalInAir();
    base.all_dofs = true;
    base.linearity = true;
    const PointTM a = identifyPoint(p, base, V, pitch);
    EXPECT_LT(a.end_residual, 0.02);
    // linearity: the theta column at half amplitude (thesis Table 3.3 amplitude 5e-4 rad)
    EXPECT_LT(a.linearity, 0.005);
    // mirroring: z and psi columns from y and theta by the quarter turn (axisymmetric rotor in axial flow)
    EXPECT_LT(a.mirror_error, 0.01);
    // time step: the thesis' 402 samples (and largest integrator steps) per pulse width against the default 50
    IdentifySettings fine = modalInAir();
    fine.pulse.samples_per_width = 402;
    const PointTM b = identifyPoint(p, fine, V, pitch);
    for (int j : {1, 2, 4, 5}) EXPECT_LT(columnError(a, b, j, 30.0), 0.005) << "column " << j;
    // pulse shape: a Gaussian pulse (smooth, spectrum half its DC value at 30 Hz) instead of the raised cosine
    IdentifySettings gauss = modalInAir();
    gauss.pulse.shape = PulseShape::Gaussian;
    const PointTM g = identifyPoint(p, gauss, V, pitch);
    for (int j : {1, 4}) EXPECT_LT(columnError(g, a, j, 30.0), 0.005) << "Gaussian pulse, column " << j;
    // pulse shape: a pulse twice as wide (f_max 15 Hz) covers 0..15 Hz with the same transfer function
    IdentifySettings wide = modalInAir();
    wide.pulse.f_max = 15.0;
    wide.pulse.record_widths = 13;
    const PointTM c = identifyPoint(p, wide, V, pitch);
    // same record length (13 widths of 1/15 s = 26 widths of 1/30 s), so the same frequency grid
    double err = 0, den = 0;
    for (std::size_t k = 1; k < c.freq.size(); ++k) {
        for (std::size_t m = 1; m < a.freq.size(); ++m)
            if (std::abs(a.freq[m] - c.freq[k]) < 1e-9)
                for (int i = 0; i < 6; ++i) {
                    err = std::max(err, std::abs(c.at(k, i, 4) - a.at(m, i, 4)));
                    den = std::max(den, std::abs(a.at(m, i, 4)));
                }
    }
    ASSERT_GT(den, 0.0);
    EXPECT_LT(err / den, 0.005);
    std::printf("linearity %.2e, mirror %.2e, step 50 vs 402 %.2e (theta column), pulse width %.2e, Gaussian %.2e, end residual "
                "%.2e\n",
                a.linearity, a.mirror_error, columnError(a, b, 4, 30.0), err / den, columnError(g, a, 4, 30.0), a.end_residual);
}

// Issue 4: modal and chain blades give the same TM below 30 Hz within the blade-model tolerance of issue 3
// (3 %). The chain (12 Gimbal segments, fully non-linear) and the modal blade (rotating Timoshenko FE modes)
// are independent discretisations of the same blade; with 6 modes the TM columns agree to ~1.6 % of the column
// maximum (the chain's own discretisation, -0.2 % in the flap frequency, and its non-linear bending-torsion
// coupling under the steady load make the rest); the thesis' 3 modes lack the torsion mode (mode 4 of this
// blade) and differ by ~3.6 % in the theta column, which is printed, not asserted.
TEST(IdentifyQuality, ModalAndChainBladesGiveTheSameTm) {
    const propeller::PropellerDefinition& p = whirl::test::referencePropeller();
    const double V = 142.0, pitch = 41 * kDegToRad;
    IdentifySettings chain;
    chain.sim.blades = sim::BladeModel::Chain;
    chain.sim.n_segments = 12;
    chain.pulse.record_widths = 12;  // 0.4 s: 5 Hz resolution below 30 Hz, the blade responses have died out
    const PointTM c = identifyPoint(p, chain, V, pitch);
    EXPECT_LT(c.end_residual, 0.02);
    IdentifySettings modal = chain;
    modal.sim.blades = sim::BladeModel::Modal;
    modal.sim.n_modes = 6;
    const PointTM m6 = identifyPoint(p, modal, V, pitch);
    modal.sim.n_modes = 3;
    const PointTM m3 = identifyPoint(p, modal, V, pitch);
    for (int j : {1, 4}) EXPECT_LT(columnError(m6, c, j, 30.0), 0.03) << "column " << j;
    std::printf("modal vs chain TM below 30 Hz (of the column maximum): y column %.4f (6 modes) %.4f (3 modes); theta column "
                "%.4f (6 modes) %.4f (3 modes)\n",
                columnError(m6, c, 1, 30.0), columnError(m3, c, 1, 30.0), columnError(m6, c, 4, 30.0), columnError(m3, c, 4, 30.0));
}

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
    const sim::PropellerDefinition& p = whirl::test::referencePropeller();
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

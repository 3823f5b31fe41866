// The reference propeller (models/propeller.yaml) reproduces the thesis' global data, and the stiffness
// and mass scales act as the thesis states.
// Reference: thesis Table 3.2 (blade mass 1.542 kg, all-blade polar inertia 3.597 kg m^2, transverse
// 1.806 kg m^2, 5 blades, D = 2.5 m, Omega = 168.3 rad/s), §2.3.3 / SPEC §4 (first blade frequency ~1.5P
// = 40.7 Hz at Omega), §3.1.2 Eq. 3.2 (omega_0 = sqrt(k_scale/m_scale) * omega_0,nominal).
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>

#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/plausibility.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/blade_mesh.hpp"

using namespace whirl;
using namespace whirl::propeller;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }
double firstFreq(const BladeDefinition& b, double collective, double omega, std::string* kind = nullptr) {
    const BeamModel beam(discretiseBlade(b, collective));
    const ModalAnalysis ma = analyseModes(beam, omega, 1, 0.0);
    if (kind) *kind = ma.modes[0].kind;
    return ma.modes[0].freq_hz;
}
}  // namespace

TEST(ReferencePropeller, GlobalDataOfThesisTable32) {
    const PropellerDefinition& p = reference();
    EXPECT_EQ(p.n_blades, 5);
    EXPECT_DOUBLE_EQ(2 * p.tipRadius(), 2.5);
    EXPECT_DOUBLE_EQ(p.omega, 168.3);
    EXPECT_EQ(p.rotation, RotationSense::MinusX);
    const PropellerMassProperties pm = propellerMassProperties(p, p.collectiveFor(p.nominal_pitch_075));
    EXPECT_NEAR(pm.blade_mass / 1.542 - 1, 0.0, 0.01);
    EXPECT_NEAR(pm.total_mass / 7.71 - 1, 0.0, 0.01);
    EXPECT_NEAR(pm.blades_polar / 3.597 - 1, 0.0, 0.01);
    EXPECT_NEAR(pm.blades_transverse / 1.806 - 1, 0.0, 0.01);
    // axisymmetric (N >= 3): I_yy = I_zz, no products of inertia
    EXPECT_NEAR(pm.inertia_P[1][1], pm.inertia_P[2][2], 1e-12);
    EXPECT_NEAR(pm.inertia_P[0][1], 0.0, 1e-12);
    EXPECT_NEAR(pm.inertia_P[1][2], 0.0, 1e-12);
}

TEST(ReferencePropeller, FirstFlapFrequencyIsOnePointFiveP) {
    const PropellerDefinition& p = reference();
    std::string kind;
    const double f = firstFreq(p.blade, p.collectiveFor(p.nominal_pitch_075), p.omega, &kind);
    EXPECT_EQ(kind, "flap");
    EXPECT_NEAR(f / 40.7 - 1, 0.0, 0.01);
    EXPECT_NEAR(f / (p.omega / (2 * kPi)), 1.52, 0.02);
    // centrifugal stiffening is substantial: the non-rotating first frequency is well below
    EXPECT_LT(firstFreq(p.blade, p.collectiveFor(p.nominal_pitch_075), 0.0), 0.8 * f);
}

TEST(ReferencePropeller, DiscretisedMassConvergesToReference) {
    const PropellerDefinition& p = reference();
    const BladeMassProperties mp = bladeMassProperties(p.blade, 0.0);
    const BeamModel beam(discretiseBlade(p.blade, 0.0));
    EXPECT_NEAR(beam.discretisedMass() / mp.mass - 1, 0.0, 1e-3);  // 25 elements, midpoint sections
}

TEST(ReferencePropeller, StiffnessAndMassScalesActAsSqrtKOverM) {
    // thesis Eq. 3.2: non-rotating omega_0 scales with sqrt(k_scale / m_scale), exactly.
    const PropellerDefinition& p = reference();
    const double coll = p.collectiveFor(p.nominal_pitch_075);
    const double f0 = firstFreq(p.blade, coll, 0.0);
    for (auto [k, m] : {std::pair{4.0, 1.0}, {0.25, 1.0}, {1.0, 0.25}, {2.0, 2.0}, {10.0, 0.5}}) {
        BladeDefinition b = p.blade;
        b.k_scale = k;
        b.m_scale = m;
        EXPECT_NEAR(firstFreq(b, coll, 0.0) / f0, std::sqrt(k / m), 1e-9) << "k " << k << " m " << m;
    }
    // rotating: the centrifugal part scales with mass like the inertia, so k_scale = m_scale keeps the
    // rotating frequency too, while k_scale alone moves it by less than sqrt(k)
    BladeDefinition b = p.blade;
    b.k_scale = b.m_scale = 2.0;
    const double fr = firstFreq(p.blade, coll, p.omega);
    EXPECT_NEAR(firstFreq(b, coll, p.omega) / fr, 1.0, 1e-9);
    b.m_scale = 1.0;
    const double fk = firstFreq(b, coll, p.omega);
    EXPECT_GT(fk / fr, 1.0);
    EXPECT_LT(fk / fr, std::sqrt(2.0));
}

TEST(ReferencePropeller, MassScaleKeepsPolarInertia) {
    // thesis §3.1.2: with m_scale the propeller's total polar inertia stays 3.597 kg m^2.
    PropellerDefinition p = reference();
    const double coll = p.collectiveFor(p.nominal_pitch_075);
    const double nominal = propellerMassProperties(p, coll).inertia_P[0][0];
    for (double m : {0.5, 2.0}) {
        p.blade.m_scale = m;
        const PropellerMassProperties pm = propellerMassProperties(p, coll);
        EXPECT_NEAR(pm.blade_mass / 1.542, m, 0.01 * m);
        EXPECT_NEAR(pm.inertia_P[0][0], nominal, 1e-9);
        EXPECT_NEAR(pm.polar_compensation, (1 - m) * pm.blades_polar / m, 1e-9);
    }
}

TEST(ReferencePropeller, RotationSenseIsAMirrorImage) {
    // plus_x is the mirror image through the x-y plane of P: same masses, same polar/transverse inertia,
    // same blade frequencies.
    PropellerDefinition p = reference();
    const double coll = p.collectiveFor(p.nominal_pitch_075);
    const PropellerMassProperties a = propellerMassProperties(p, coll);
    p.rotation = RotationSense::PlusX;
    const PropellerMassProperties b = propellerMassProperties(p, coll);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.inertia_P[i][i], b.inertia_P[i][i], 1e-12);
}

// Implausible inputs (valid numbers in the wrong unit) are warned about, never silent: omega typed in rpm (the
// reference propeller's 1607 rpm as rad/s: helical tip Mach sqrt(V^2 + (Omega R)^2) / a = 5.9, a = 340.3 m/s at
// sea level) and station radii in mm in an SI file (a 1250 m propeller). The reference propeller itself, up to
// 1.4 V_D (tip Mach 0.85), raises none.
TEST(ReferencePropeller, ImplausibleUnitsAreWarned) {
    const PropellerDefinition& ref = whirl::test::referencePropeller();
    const std::vector<double> speeds = {0.2 * 142.0, 142.0, 1.4 * 142.0};
    EXPECT_TRUE(plausibilityWarnings(ref, speeds).empty());
    EXPECT_NEAR(helicalTipMach(ref, 1.4 * 142.0), std::hypot(1.4 * 142.0, 168.3 * 1.25) / 340.3, 1e-12);
    EXPECT_LT(helicalTipMach(ref, 1.4 * 142.0), PlausibilityLimits::kMaxTipMach);
    PropellerDefinition rpm = ref;
    rpm.omega = ref.omega * 30 / kPi;  // 1607 "rad/s"
    const double M = std::hypot(1.4 * 142.0, rpm.omega * 1.25) / 340.3;  // at the highest speed
    EXPECT_NEAR(helicalTipMach(rpm, 1.4 * 142.0), M, 1e-12);
    std::vector<std::string> w = plausibilityWarnings(rpm, speeds);
    ASSERT_EQ(w.size(), 1u);
    for (const std::string& k : {std::string("propeller.yaml"), std::string("key 'propeller.omega'"), fmt::format("{:.3g}", M), std::string("rpm")})
        EXPECT_NE(w[0].find(k), std::string::npos) << k << " not in: " << w[0];
    EXPECT_GT(M, 5.0);
    PropellerDefinition mm = ref;
    for (Station& st : mm.blade.stations) st.r *= 1000;
    w = plausibilityWarnings(mm, {142.0});
    ASSERT_GE(w.size(), 1u);
    for (const std::string& k : {fmt::format("propeller.yaml:{}", ref.blade.stations.back().line), std::string("blade.stations[11].r"),
                                 std::string("1250 m"), std::string("in mm")})
        EXPECT_NE(w[0].find(k), std::string::npos) << k << " not in: " << w[0];
    PropellerDefinition tiny = ref;  // metres typed as... a 2.5 cm propeller
    for (Station& st : tiny.blade.stations) st.r *= 0.02;
    EXPECT_EQ(plausibilityWarnings(tiny, {10.0}).size(), 1u);
}

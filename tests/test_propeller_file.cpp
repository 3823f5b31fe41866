// The reference propeller (models/propeller.yaml) as whirl_propeller reads it (no simulation): the thesis' global
// data, the mass scale, the rotation sense, the plausibility warnings and the Houbolt-Reed inputs of a propeller file.
// Reference: thesis Table 3.2 (blade mass 1.542 kg, all-blade polar inertia 3.597 kg m^2, transverse 1.806 kg m^2,
// 5 blades, D = 2.5 m, Omega = 168.3 rad/s), §3.1.2 (m_scale keeps the polar inertia), §2.3.2 Eq. 2.16-2.19 (the
// Houbolt-Reed propeller: N, R, Omega, lift slope, chord c(r) along the blade, the polar inertia of its gyroscopic
// term). The blade's frequencies and discretisation: test_propeller_model.cpp (whirl_sim).
#include <gtest/gtest.h>

#include "reference_propeller_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "whirl/propeller/hr_inputs.hpp"
#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/plausibility.hpp"

using namespace whirl;
using namespace whirl::propeller;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }

// models/propeller.yaml with `from` replaced by `to`, written to a test folder; returns its path
std::string editedReference(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = reference().text;
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("models/propeller.yaml has no '" + from + "'");
    text.replace(at, from.size(), to);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("whirl_propeller_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::filesystem::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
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

// The Houbolt-Reed inputs of the reference propeller file: its global data, the chord on 41 equally spaced stations from
// root to tip against the tests' own linear reading of the file's stations, and the polar inertia of the gyroscopic
// term: the blades' 3.597 kg m^2 (Table 3.2; no hub, no extra inertia in the file), plus extra_polar_inertia when the
// file gives one, and unchanged by m_scale with keep_polar_inertia (thesis §3.1.2).
TEST(ReferencePropeller, HouboltReedInputsOfThePropellerFile) {
    const PropellerDefinition& p = reference();
    const HouboltReedInputs h = houboltReedInputs(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    EXPECT_EQ(h.n_blades, 5);
    EXPECT_EQ(h.radius, 1.25);
    EXPECT_EQ(h.omega, 168.3);
    EXPECT_EQ(h.rotation, RotationSense::MinusX);
    EXPECT_EQ(h.lift_slope, 2 * kPi);
    EXPECT_EQ(h.rho, 1.255);
    ASSERT_EQ(h.r.size(), 41u);
    ASSERT_EQ(h.chord.size(), 41u);
    EXPECT_EQ(h.r.front(), p.blade.stations.front().r);
    EXPECT_EQ(h.r.back(), 1.25);
    for (std::size_t i = 0; i < h.r.size(); ++i) {
        if (i > 0) {
            EXPECT_NEAR(h.r[i] - h.r[i - 1], (1.25 - h.r.front()) / 40, 1e-14) << i;
        }
        EXPECT_NEAR(h.chord[i], whirl::test::stationLinear(p, h.r[i], [](const Station& s) { return s.chord; }), 1e-15) << h.r[i];
    }
    EXPECT_NEAR(h.polar_inertia / 3.597 - 1, 0.0, 0.01);
    EXPECT_EQ(h.polar_inertia, propellerMassProperties(p, p.collectiveFor(p.nominal_pitch_075)).blades_polar);
    const HouboltReedInputs extra =
        houboltReedInputs(editedReference("extra.yaml", "extra_polar_inertia: 0.0", "extra_polar_inertia: 3.093"));
    EXPECT_NEAR(extra.polar_inertia - h.polar_inertia, 3.093, 1e-12);
    const HouboltReedInputs heavy = houboltReedInputs(editedReference("heavy.yaml", "m_scale: 1.0", "m_scale: 2.0"));
    EXPECT_NEAR(heavy.polar_inertia, h.polar_inertia, 1e-9);
    EXPECT_EQ(heavy.chord, h.chord);
}

// The reference propeller's blade (models/propeller.yaml) as discretised: its first frequency, its discretised mass,
// and the stiffness and mass scales act as the thesis states (its global data without the simulation:
// test_propeller_file.cpp).
// Reference: thesis Table 3.2 (blade mass 1.542 kg, all-blade polar inertia 3.597 kg m^2, transverse
// 1.806 kg m^2, 5 blades, D = 2.5 m, Omega = 168.3 rad/s), §2.3.3 / SPEC §4 (first blade frequency ~1.5P
// = 40.7 Hz at Omega), §3.1.2 Eq. 3.2 (omega_0 = sqrt(k_scale/m_scale) * omega_0,nominal).
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>

#include "whirl/propeller/mass_properties.hpp"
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

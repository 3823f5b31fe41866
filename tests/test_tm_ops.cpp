// TM post-processing (thesis §4.1, Appendix A.2), each against a hand-made case, and the rotation-sense
// flip against the identified mirrored propeller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/identify/identify.hpp"
#include "whirl/identify/tm_ops.hpp"
#include "whirl/identify/tm_set.hpp"
#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/model_file.hpp"

#include "reference_propeller.hpp"

using namespace whirl;
using namespace whirl::identify;
using namespace whirl::tm;  // the TM operations (whirl/tm/ops.hpp)
using cd = std::complex<double>;

namespace {
// a TM set with given V and f and H_ij = value(v, f, i, j)
template <class F>
whirl::tm::TransferMatrixSet make(const std::vector<double>& V, const std::vector<double>& f, F value) {
    whirl::tm::TransferMatrixSet t;
    t.resize(V.size(), f.size());
    t.V = V;
    t.freq = f;
    for (std::size_t a = 0; a < V.size(); ++a)
        for (std::size_t k = 0; k < f.size(); ++k)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) t.at(a, k, i, j) = value(V[a], f[k], i, j);
    return t;
}
cd generic(double v, double f, int i, int j) { return cd(1 + i + 10 * j + 0.1 * v, 0.5 * f - i * j + 0.01 * v * f); }
}  // namespace

TEST(TmOps, RemoveMassLeavesOnlyGyroscopicTerms) {
    const double m = 7.71, Ip = 3.597, It = 1.806, Om = 168.3;
    auto rigid = [&](double, double f, int i, int j) -> cd {
        const double w = 2 * kPi * f;
        const double M[6] = {m, m, m, Ip, It, It};
        if (i == j) return M[i] * w * w;
        if (i == 4 && j == 5) return cd(0, w * Om * Ip);
        if (i == 5 && j == 4) return cd(0, -w * Om * Ip);
        return 0.0;
    };
    auto t = make({50, 100}, {0, 5, 10, 30}, rigid);
    removeMass(t, m, Ip, It, true);
    for (std::size_t k = 0; k < 4; ++k)
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                const bool gyro = (i == 4 && j == 5) || (i == 5 && j == 4);
                EXPECT_NEAR(std::abs(t.at(1, k, i, j) - (gyro ? rigid(0, t.freq[k], i, j) : 0.0)), 0.0, 1e-9);
            }
    EXPECT_TRUE(t.mass_removed);
    EXPECT_THROW(removeMass(t, m, Ip, It, true), Error);  // twice
    // without axial identification x and phi are left alone
    auto u = make({50}, {10}, rigid);
    removeMass(u, m, Ip, It, false);
    EXPECT_NEAR(std::abs(u.at(0, 0, 0, 0) - rigid(0, 10, 0, 0)), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(u.at(0, 0, 1, 1)), 0.0, 1e-9);
}

// The mass removal (thesis Eq. 4.2-4.3) of a TM set takes each speed's mass matrix at that speed's own trim pitch: the
// blades' inertia about the hub depends on the pitch (each section's second-moment tensor turns with its blade angle;
// the mass does not). Before, the first speed's pitch served every speed. Here the rigid rotor in vacuum is identified
// at two speeds with very different pitches (linear method: H = the analytic inertia and gyroscopic terms of the
// simulated blades to 1e-8, tests/test_linear_tm.cpp). The removal subtracts the exact integral of the stations
// (propellerMassProperties); what stays on the diagonal is the difference to the inertia the Simbody model carries (its
// 25 beam elements, whirl::test::rigidProps), ~7e-4 of it, at each speed's own pitch to 1e-8, while a wrong pitch
// (the 20 deg of the first speed at 50 deg) is off by the pitch effect, 1.6e-3 of It.
TEST(TmOps, MassRemovalUsesEachSpeedsOwnTrimPitch) {
    const propeller::PropellerDefinition p = whirl::test::referencePropeller();
    const double pitch[2] = {20 * kDegToRad, 50 * kDegToRad};
    propeller::PropellerMassProperties exact[2];
    whirl::test::RigidProps simulated[2];
    for (int i = 0; i < 2; ++i) {
        exact[i] = propeller::propellerMassProperties(p, p.collectiveFor(pitch[i]));
        simulated[i] = whirl::test::rigidProps(p, pitch[i]);
    }
    // what depends on the pitch: not the mass; the polar and transverse inertia
    EXPECT_EQ(exact[0].total_mass, exact[1].total_mass);
    const double dIt = std::abs(exact[1].inertia_P[1][1] / exact[0].inertia_P[1][1] - 1);
    const double dIp = std::abs(exact[1].inertia_P[0][0] / exact[0].inertia_P[0][0] - 1);
    std::printf("pitch 20 -> 50 deg: It %.6g -> %.6g kg m^2 (%.3g), Ip %.6g -> %.6g kg m^2 (%.3g)\n", exact[0].inertia_P[1][1],
                exact[1].inertia_P[1][1], dIt, exact[0].inertia_P[0][0], exact[1].inertia_P[0][0], dIp);
    EXPECT_GT(dIt, 1e-3);
    ConfigSpec c;
    c.name = "pitches";
    c.prop = p;
    c.set.method = TmMethod::Linear;
    c.set.sim.blades = sim::BladeModel::Rigid;
    c.set.sim.rho = 0.0;
    c.v = {50.0, 150.0};
    const std::vector<PointTM> pts = {identifyPoint(p, c.set, c.v[0], pitch[0]), identifyPoint(p, c.set, c.v[1], pitch[1])};
    whirl::tm::TransferMatrixSet t = assembleTmSet(c, pts);
    ASSERT_EQ(t.trim_pitch_075, std::vector<double>(pitch, pitch + 2));
    removePropellerMass(t, "pitches", false);
    double err = 0, left = 0;
    for (std::size_t iv = 0; iv < 2; ++iv)
        for (std::size_t k = 1; k < t.nf(); ++k) {
            const double w2 = std::pow(2 * kPi * t.freq[k], 2);
            const double It = exact[iv].inertia_P[1][1], m = exact[iv].total_mass;
            for (int i : {1, 2}) {
                err = std::max(err, std::abs(t.at(iv, k, i, i) - (simulated[iv].m - m) * w2) / (m * w2));
                left = std::max(left, std::abs(t.at(iv, k, i, i)) / (m * w2));
            }
            for (int i : {4, 5}) {
                err = std::max(err, std::abs(t.at(iv, k, i, i) - (simulated[iv].I(i - 3, i - 3) - It) * w2) / (It * w2));
                left = std::max(left, std::abs(t.at(iv, k, i, i)) / (It * w2));
            }
        }
    std::printf("left on the diagonal: %.3g of the entry (the beam elements' inertia against the exact integral); against "
                "that difference at each speed's own pitch: %.3g\n", left, err);
    EXPECT_LT(err, 1e-8);
}

TEST(TmOps, UnitConversionFactorsAndRoundTrip) {
    auto t = make({80}, {3}, generic);
    const auto orig = t;
    convertUnits(t, "t-mm-s");
    EXPECT_NEAR(std::abs(t.at(0, 0, 1, 1) - orig.at(0, 0, 1, 1) * 1e-3), 0.0, 1e-12);  // N/m -> N/mm
    EXPECT_NEAR(std::abs(t.at(0, 0, 4, 4) - orig.at(0, 0, 4, 4) * 1e3), 0.0, 1e-9);    // N m/rad -> N mm/rad
    EXPECT_NEAR(std::abs(t.at(0, 0, 1, 4) - orig.at(0, 0, 1, 4)), 0.0, 1e-12);         // N/rad
    EXPECT_NEAR(std::abs(t.at(0, 0, 4, 1) - orig.at(0, 0, 4, 1)), 0.0, 1e-12);         // N m/m = N
    EXPECT_EQ(t.units, "t-mm-s");
    convertUnits(t, "SI");
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(std::abs(t.at(0, 0, i, j) - orig.at(0, 0, i, j)), 0.0, 1e-9);
    EXPECT_EQ(t.operations.size(), 2u);
}

TEST(TmOps, AxisTurnsAndGeneralRotation) {
    auto t = make({80}, {3}, generic);
    const auto orig = t;
    turnXY180(t);
    const double s[6] = {-1, -1, 1, -1, -1, 1};  // x, y and the rotations about them flip
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(std::abs(t.at(0, 0, i, j) - s[i] * s[j] * orig.at(0, 0, i, j)), 0.0, 1e-12);
    turnXY180(t);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(std::abs(t.at(0, 0, i, j) - orig.at(0, 0, i, j)), 0.0, 1e-12);
    // an isotropic (axisymmetric) lateral TM is invariant under any rotation about x
    auto iso = make({80}, {3}, [](double, double, int i, int j) -> cd {
        const cd a(3, 1), b(-2, 0.5), c(1, 2), d(0.3, -4);  // H_yy=H_zz=a, H_yz=-H_zy=b, H_th,th=c, H_th,psi=d
        if ((i == 1 && j == 1) || (i == 2 && j == 2)) return a;
        if (i == 1 && j == 2) return b;
        if (i == 2 && j == 1) return -b;
        if ((i == 4 && j == 4) || (i == 5 && j == 5)) return c;
        if (i == 4 && j == 5) return d;
        if (i == 5 && j == 4) return -d;
        return 0.0;
    });
    const auto iso0 = iso;
    const double a = 0.7;
    rotateAxes(iso, {{{1, 0, 0}, {0, std::cos(a), std::sin(a)}, {0, -std::sin(a), std::cos(a)}}}, "about x by 0.7 rad");
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(std::abs(iso.at(0, 0, i, j) - iso0.at(0, 0, i, j)), 0.0, 1e-12);
    EXPECT_THROW(rotateAxes(iso, {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, "reflection"), Error);
}

TEST(TmOps, Masks) {
    for (int mask : {1, 2, 3}) {
        auto t = make({80}, {3}, generic);
        applyMask(t, mask);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                const bool ax_i = i == 0 || i == 3, ax_j = j == 0 || j == 3;
                bool kept = !ax_i && !ax_j;
                if (mask == 2) kept = kept || (i == 0 && j == 0);
                if (mask == 3) kept = kept || (ax_i && ax_j);
                EXPECT_EQ(t.at(0, 0, i, j) == 0.0, !kept) << "mask " << mask << " " << i << j;
            }
    }
    auto t = make({80}, {3}, generic);
    EXPECT_THROW(applyMask(t, 4), Error);
}

TEST(TmOps, VelocityInterpolation) {
    auto t = make({30, 60, 90}, {0, 2, 4}, generic);
    const auto o = interpolateV(t, {0, 15, 30, 45, 60, 90}, false);
    for (std::size_t k = 0; k < 3; ++k)
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                EXPECT_EQ(o.at(0, k, i, j), cd(0.0));                                             // zero TM at V = 0
                EXPECT_NEAR(std::abs(o.at(1, k, i, j) - 0.5 * t.at(0, k, i, j)), 0.0, 1e-12);     // linear to zero
                EXPECT_EQ(o.at(2, k, i, j), t.at(0, k, i, j));                                    // exact at nodes
                EXPECT_NEAR(std::abs(o.at(3, k, i, j) - 0.5 * (t.at(0, k, i, j) + t.at(1, k, i, j))), 0.0, 1e-12);
                EXPECT_EQ(o.at(5, k, i, j), t.at(2, k, i, j));
            }
    const auto q = interpolateV(t, {15}, true);
    EXPECT_NEAR(std::abs(q.at(0, 1, 2, 3) - 0.25 * t.at(0, 1, 2, 3)), 0.0, 1e-12);  // (V / V_min)^2
    EXPECT_THROW(interpolateV(t, {100}, false), Error);
    EXPECT_NO_THROW(interpolateV(t, {100}, false, true));
}

TEST(TmOps, RotationSenseFlipEqualsTheMirroredPropeller) {
    // Identify the propeller (rigid blades, aerodynamics, axial DOFs too) for both rotation senses: the
    // plus_x TM equals the flipped minus_x TM. Thesis Eq. A.2 agrees on the lateral block but not on the
    // thrust/torque couplings H_x,phi and H_phi,x, which are non-zero here (the hub roll changes the
    // absolute spin rate): A.2 was not verified in the thesis (Appendix A.2) and is wrong there.
    propeller::PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    IdentifySettings set;
    set.sim.blades = sim::BladeModel::Rigid;
    set.axial = true;
    set.pulse.record_widths = 20;
    auto toTm = [](const PointTM& pt) {
        whirl::tm::TransferMatrixSet t;
        t.resize(1, pt.freq.size());
        t.V = {pt.v};
        t.freq = pt.freq;
        for (std::size_t k = 0; k < pt.freq.size(); ++k)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) t.at(0, k, i, j) = pt.at(k, i, j);
        return t;
    };
    auto minus = toTm(identifyPoint(p, set, 100.0, 35 * kDegToRad));
    p.rotation = RotationSense::PlusX;
    const auto plus = toTm(identifyPoint(p, set, 100.0, 35 * kDegToRad));
    auto flipped = minus;
    flipRotationSense(flipped);
    const Mat6 A2 = thesisA2Signs();
    double scale = 0, err = 0, errA2_lat = 0, errA2_xphi = 0, cross = 0;
    for (std::size_t k = 1; k < plus.nf(); ++k)
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                scale = std::max(scale, std::abs(plus.at(0, k, i, j)));
                const bool ax_i = i == 0 || i == 3, ax_j = j == 0 || j == 3;
                if (ax_i != ax_j) {
                    // axial-lateral couplings vanish in linear theory for an axisymmetric rotor in axial flow
                    // (the blades' first-harmonic contributions cancel for N >= 2); what is identified there is
                    // the second-order (even in the amplitude) response, which no linear sign flip maps
                    cross = std::max(cross, std::abs(plus.at(0, k, i, j)));
                    continue;
                }
                err = std::max(err, std::abs(flipped.at(0, k, i, j) - plus.at(0, k, i, j)));
                const double e = std::abs(A2[i][j] * minus.at(0, k, i, j) - plus.at(0, k, i, j));
                const bool lat = i != 0 && i != 3 && j != 0 && j != 3;
                if (lat) errA2_lat = std::max(errA2_lat, e);
                if ((i == 0 && j == 3) || (i == 3 && j == 0)) errA2_xphi = std::max(errA2_xphi, e / std::abs(plus.at(0, k, i, j)));
            }
    // the axial block carries a second-order (even) part too: the spin-rate change of a hub roll changes the
    // thrust with both signs of phi alike, so the flip holds to the identification's linearity (5e-4 rad pulse)
    EXPECT_LT(err / scale, 1e-3);
    EXPECT_LT(cross / scale, 2e-3);
    EXPECT_LT(errA2_lat / scale, 1e-9);
    EXPECT_NEAR(errA2_xphi, 2.0, 1e-6) << "A.2 keeps the sign of H_x,phi / H_phi,x where it must flip";
}

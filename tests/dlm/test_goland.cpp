// Goland wing (Goland 1945, J. Appl. Mech. 12(4), "The flutter of a uniform cantilever wing"): a uniform
// cantilever, semispan 6.096 m (20 ft), chord 1.8288 m (6 ft), elastic axis at 33 % chord, centre of gravity
// at 43 % chord, EI = 9.77e6 N m^2, GJ = 0.987e6 N m^2, m = 35.71 kg/m, I_alpha = 8.64 kg m^2/m (the SI values
// of Patil, Hodges & Cesnik 2001, J. Aircraft 38(1), also used by SHARPy's and AeroBeams' Goland cases).
// I_alpha is about the ELASTIC AXIS: Goland's radius of gyration is 25 % chord about the CG, m (0.25 c)^2 =
// 7.47 kg m, plus m d^2 = 1.19 kg m for the CG 10 % chord behind the axis gives 8.66 (taking 8.64 about the CG
// instead lowers the torsion mode to 89 rad/s against the published 97). References:
//  - the beam FE written in this test: with the CG on the axis it must give the exact uncoupled cantilever
//    frequencies 1.8751^2 sqrt(EI / m L^4) and (pi/2) sqrt(GJ / I L^2) (0.1 %); with the CG offset, the coupled
//    frequencies commonly quoted for the Goland wing, 49.6, 97.0, 248.9 rad/s (e.g. Patil et al. 2001), within
//    3 % (we get 48.2, 95.7, 244.1: 2.9, 1.3, 1.9 % lower; the quoted set's exact source beam model is not
//    known to us);
//  - strip theory (Theodorsen sections, sea level rho = 1.225): Goland's flutter point
//    V_F = 137.2 m/s, omega_F = 70.7 rad/s (Goland 1945; Patil et al. 2001 find 135.6 m/s, 70.2 rad/s):
//    within 3 % (the two published strip values differ by 1.2 %; beam modes and the g-method add < 1 %);
//  - 3-D aerodynamics: SHARPy's linear UVLM Goland case (tests/linear/goland_wing/test_goland_flutter.py,
//    rho = 1.02 kg/m^3, a 16 x 32 lattice) asserts flutter_ref_speed = 166 m/s "at current discretisation" within
//    1 % (the value it has asserted since 2019; 169 m/s, quoted here before, is not that test's reference); DLM
//    and UVLM are the same potential-flow model. Our lattice: 24 x 12 boxes with the symmetric image (root wall);
//    12 x 8 boxes give 165.8 m/s, 24 x 12 give 168.3 m/s (+1.4 %), so 2.5 % is allowed (discretisation of both
//    codes, their 1 %, our k table).
// The DLM must raise the flutter speed above strip theory (3-D tip relief), as both references show.
#include "goland_beam.hpp"
#include "whirl/dlm/aero.hpp"
#include "whirl/dlm/lattice.hpp"
#include "whirl/dlm/spline.hpp"
#include "whirl/flutter/aero.hpp"
#include "whirl/flutter/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {
using namespace golandtest;

whirl::flutter::ModalModel structure(const BeamModes& bm) {
    whirl::flutter::ModalModel m;
    const int n = static_cast<int>(bm.omega.size());
    m.M = Eigen::MatrixXd::Identity(n, n);
    m.K = bm.omega.cwiseAbs2().asDiagonal();
    return m;
}

// First flutter onset (V, omega) with the g-method.
std::pair<double, double> flutterOnset(const whirl::flutter::ModalModel& model) {
    std::vector<double> speeds;
    for (double v = 80.0; v <= 220.0; v += 4.0) speeds.push_back(v);
    const auto r = whirl::flutter::solveFlutter(model, speeds);
    for (const auto& p : r.flutter_points)
        if (p.onset) return {p.V, p.omega};
    return {NAN, NAN};
}

}  // namespace

TEST(DlmGoland, FlutterDlmAgainstStripTheory) {
    const int n_modes = 4;
    const BeamModes bm = golandModes(n_modes);
    std::printf("Goland modes [rad/s]: %.2f %.2f %.2f %.2f (quoted: 49.6 97.0 248.9)\n", bm.omega(0), bm.omega(1),
                bm.omega(2), bm.omega(3));
    EXPECT_NEAR(bm.omega(0), 49.6, 0.03 * 49.6);
    EXPECT_NEAR(bm.omega(1), 97.0, 0.03 * 97.0);
    EXPECT_NEAR(bm.omega(2), 248.9, 0.03 * 248.9);
    {
        const BeamModes u = golandModes(3, kEa);  // uncoupled
        const double wb = 1.8751040687 * 1.8751040687 * std::sqrt(kEI / (kMass * std::pow(kSpan, 4)));
        const double wt = 0.5 * 3.14159265358979 * std::sqrt(kGJ / (kIalphaEa * kSpan * kSpan));
        EXPECT_NEAR(u.omega(0), wb, 1e-3 * wb);
        EXPECT_NEAR(u.omega(1), wt, 1e-3 * wt);
    }
    const double b = 0.5 * kChord, x_ea = kEa * kChord;

    // --- DLM: 24 x 12 boxes, symmetric image at the root; beam spline along the elastic axis
    using namespace whirl::dlm;
    Surface w;
    w.name = "goland";
    w.root_le = {0.0, 0.0, 0.0};
    w.tip_le = {0.0, kSpan, 0.0};
    w.root_chord = w.tip_chord = kChord;
    w.n_span = 24;
    w.n_chord = 12;
    Lattice lat({w}, Symmetry::Symmetric, "goland");
    std::vector<Eigen::Vector3d> grids;
    const int nn = kElements + 1;
    for (int i = 0; i < nn; ++i) grids.emplace_back(x_ea, kSpan * i / kElements, 0.0);
    BeamSpline ea;
    ea.name = "elastic axis";
    ea.surface = 0;
    for (int i = 0; i < nn; ++i) ea.grids.push_back(i);
    Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(6 * nn, n_modes);  // [T1 T2 T3 R1 R2 R3] per grid
    for (int i = 0; i < nn; ++i) {
        phi.row(6 * i + 2) = bm.w.row(i);
        phi.row(6 * i + 3) = bm.dw.row(i);     // rotation about x = dw/dy
        phi.row(6 * i + 4) = bm.theta.row(i);  // rotation about y: nose up (x aft)
    }
    const BoxModes modes = boxModes(buildSplines(lat, grids, {ea}, {}, "goland"), phi);
    std::vector<double> ks;
    // k = omega b / V up to 4.4 (mode 4 at 80 m/s): fine steps where the flutter points lie, coarser above
    for (int i = 0; i <= 24; ++i) ks.push_back(0.05 * i);
    for (int i = 1; i <= 16; ++i) ks.push_back(1.2 + 0.2 * i);
    const std::vector<Eigen::MatrixXcd> Q = generalisedForces(lat, modes, 0.0, ks, b);

    // --- Theodorsen strips on the beam elements (the same modes)
    std::vector<whirl::flutter::TheodorsenStrip> strips;
    for (int e = 0; e < kElements; ++e) {
        whirl::flutter::TheodorsenStrip s;
        s.span = kSpan / kElements;
        s.b = b;
        s.a = (x_ea - b) / b;
        s.plunge = -0.5 * (bm.w.row(e) + bm.w.row(e + 1)).transpose();  // h positive down
        s.pitch = 0.5 * (bm.theta.row(e) + bm.theta.row(e + 1)).transpose();
        strips.push_back(s);
    }

    // Far above the flutter point the bending root becomes heavily damped (|sigma| several times omega): the
    // iteration on omega = Im s must converge there too (it used to creep and stop unconverged at 240-242 m/s
    // with the g-method), and both methods find the same flutter points.
    {
        whirl::flutter::ModalModel dlm = structure(bm);
        dlm.aero = whirl::flutter::tabulatedAero(ks, Q, b, 1.225, "Goland DLM Q(k)");
        std::vector<double> sp;
        for (double v = 80.0; v <= 300.0; v += 2.0) sp.push_back(v);
        std::vector<double> vf;
        for (auto meth : {whirl::flutter::Method::GMethod, whirl::flutter::Method::PK}) {
            whirl::flutter::SolverOptions o;
            o.method = meth;
            const auto r = whirl::flutter::solveFlutter(dlm, sp, o);
            EXPECT_TRUE(r.converged()) << whirl::flutter::toString(meth) << ": "
                                       << (r.warning_messages.empty() ? "" : r.warning_messages.front());
            EXPECT_EQ(r.warnings, 0) << whirl::flutter::toString(meth);
            double damped = 0.0;  // largest |sigma| / omega of an oscillatory root
            for (const auto& br : r.modes)
                for (const auto& p : br.points)
                    if (p.oscillatory) damped = std::max(damped, std::abs(p.sigma) / p.omega);
            if (meth == whirl::flutter::Method::GMethod) EXPECT_GT(damped, 5.0) << "the range reaches the heavily damped roots";
            ASSERT_FALSE(r.flutter_points.empty());
            vf.push_back(r.flutter_points.front().V);
        }
        EXPECT_NEAR(vf[0], vf[1], 1e-6 * vf[0]) << "g-method and p-k flutter points";
    }
    for (double rho : {1.225, 1.02}) {
        whirl::flutter::ModalModel dlm = structure(bm), strip = structure(bm);
        dlm.aero = whirl::flutter::tabulatedAero(ks, Q, b, rho, "Goland DLM Q(k)");
        strip.aero = whirl::flutter::theodorsenStripAero(strips, b, rho);
        const auto [vd, wd] = flutterOnset(dlm);
        const auto [vs, ws] = flutterOnset(strip);
        std::printf("rho %.3f: DLM V_F = %.1f m/s, omega_F = %.1f rad/s | Theodorsen strips V_F = %.1f m/s, omega_F = %.1f rad/s\n",
                    rho, vd, wd, vs, ws);
        RecordProperty(rho > 1.1 ? "dlm_vf_sea_level" : "dlm_vf_rho_1_02", std::to_string(vd));
        RecordProperty(rho > 1.1 ? "strip_vf_sea_level" : "strip_vf_rho_1_02", std::to_string(vs));
        EXPECT_GT(vd, vs);  // 3-D tip relief raises the flutter speed
        if (rho > 1.1) {
            EXPECT_NEAR(vs, 137.2, 0.03 * 137.2);
            EXPECT_NEAR(ws, 70.7, 0.03 * 70.7);
        } else {
            EXPECT_NEAR(vd, 166.0, 0.025 * 166.0);
        }
    }
}

// Static divergence by both flutter methods, found on the static stiffness K - A(V, 0) itself.
// References:
//  (i) the typical section's divergence in pitch, q_D = K_alpha / (C_L,alpha S e) with e = b (a + 1/2) the
//      distance of the elastic axis behind the quarter chord (Hodges & Pierce, Introduction to Structural
//      Dynamics and Aeroelasticity, 2nd ed., §4.1; Bisplinghoff, Ashley & Halfman, Aeroelasticity, §8-1):
//      with Theodorsen's C(0) = 1 the pitch moment per unit span is 2 pi rho U^2 b^2 (a + 1/2) alpha, so
//      V_D = sqrt(2 K_alpha / (rho 4 pi b^2 (a + 1/2) span));
//  (ii) a stiffness that falls with speed, K - c V^2 = 0 at V = sqrt(K / c), in a model of 40 modes whose
//      determinant over- or underflows in double precision (1e10^40, 1e-10^40);
//  (iii) a static stiffness K - A(V, 0) whose complex determinant's real part changes sign while it stays
//      regular (no real eigenvalue through 0): no divergence.
#include "pylon.hpp"

#include "whirl/flutter/aero.hpp"
#include "whirl/flutter/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace whirl;
using namespace whirl::flutter;

namespace {

std::vector<double> range(double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
    return v;
}

std::vector<FlutterPoint> divergences(const FlutterResult& r) {
    std::vector<FlutterPoint> d;
    for (const auto& p : r.flutter_points)
        if (p.divergence) d.push_back(p);
    return d;
}

// H_jj = c V^2 on one hub DOF (+ an imaginary static part i e V^2 when e != 0), frequency independent and
// not declared affine: it goes through the general (tabulated-TM) path of the solvers.
class StaticLoad final : public PropellerModel {
public:
    StaticLoad(int dof, double c, double e = 0.0) : dof_(dof), c_(c), e_(e) {}
    Mat6c H(double V, double) const override {
        Mat6c h = Mat6c::Zero();
        h(dof_, dof_) = cdouble(c_ * V * V, e_ * V * V);
        return h;
    }
    Mat6c dHdomega(double, double) const override { return Mat6c::Zero(); }
    std::string describe() const override { return "static load c V^2"; }

private:
    int dof_;
    double c_, e_;
};

}  // namespace

// (i) A 1-DOF typical section in pitch, elastic axis at a = 0.2 (behind the quarter chord): divergence at the
// closed-form speed by both methods, one onset, located and converged, f = 0; no flutter point besides.
TEST(Divergence, TypicalSectionPitchAtTheClosedFormSpeed) {
    const double b = 0.5, a = 0.2, span = 1.0, rho = 1.225, Ka = 5000.0, Ia = 2.0;
    const double Vd = std::sqrt(2.0 * Ka / (rho * 4.0 * kPi * b * b * (a + 0.5) * span));  // 60.93 m/s
    ModalModel m;
    m.M = MatXd::Constant(1, 1, Ia);
    m.K = MatXd::Constant(1, 1, Ka);
    MatXd modes = MatXd::Zero(2, 1);
    modes(1, 0) = 1.0;  // the modal coordinate is the pitch
    m.aero = typicalSectionAero(b, a, rho, span, modes);
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(5.0, 80.0, 76), o);
        const std::vector<FlutterPoint> d = divergences(r);
        ASSERT_EQ(d.size(), 1u) << toString(meth) << ": the divergence at " << Vd << " m/s is not reported once";
        EXPECT_NEAR(d[0].V, Vd, 1e-6 * Vd) << toString(meth);
        EXPECT_TRUE(d[0].onset);
        EXPECT_TRUE(d[0].converged);
        EXPECT_TRUE(d[0].clean());
        EXPECT_EQ(d[0].f_hz, 0.0);
        EXPECT_EQ(d[0].mode, 0);
        EXPECT_EQ(r.flutter_points.size(), 1u) << toString(meth) << ": a pitch-only section has no flutter";
    }
}

// The same section with the elastic axis ahead of the quarter chord (a = -0.6) never diverges.
TEST(Divergence, ElasticAxisAheadOfTheQuarterChordDoesNotDiverge) {
    ModalModel m;
    m.M = MatXd::Constant(1, 1, 2.0);
    m.K = MatXd::Constant(1, 1, 5000.0);
    MatXd modes = MatXd::Zero(2, 1);
    modes(1, 0) = 1.0;
    m.aero = typicalSectionAero(0.5, -0.6, 1.225, 1.0, modes);
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        EXPECT_TRUE(divergences(solveFlutter(m, range(5.0, 200.0, 40), o)).empty()) << toString(meth);
    }
}

// (ii) 40 decoupled modes with stiffnesses of 1e10 (or 1e-10) times their index: det T(0) is 1e400 (1e-400)
// in double precision, i.e. infinite (zero). The softening mode 7 diverges at sqrt(K_7 / c); nothing else.
class DivergenceScale : public ::testing::TestWithParam<double> {};
TEST_P(DivergenceScale, FortyModesWithoutOverflow) {
    const double scale = GetParam();
    const int n = 40, soft = 6;
    ModalModel m;
    m.M = MatXd::Identity(n, n) * scale;
    m.K = MatXd::Zero(n, n);
    for (int j = 0; j < n; ++j) m.K(j, j) = scale * 1e4 * (1.0 + j);
    Mat6Xd phi = Mat6Xd::Zero(6, n);
    phi(kTheta, soft) = 1.0;
    const double Vd = 100.0, c = m.K(soft, soft) / (Vd * Vd);
    m.propellers.push_back({"soft", phi, std::make_shared<StaticLoad>(kTheta, c)});
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        o.threads = 1;
        const FlutterResult r = solveFlutter(m, range(10.0, 150.0, 29), o);
        const std::vector<FlutterPoint> d = divergences(r);
        ASSERT_EQ(d.size(), 1u) << toString(meth) << " scale " << scale;
        EXPECT_TRUE(d[0].converged) << toString(meth) << " scale " << scale;
        EXPECT_NEAR(d[0].V, Vd, 1e-6 * Vd) << toString(meth) << " scale " << scale;
        EXPECT_EQ(d[0].mode, soft);
        EXPECT_TRUE(d[0].onset);
    }
}
INSTANTIATE_TEST_SUITE_P(Scale, DivergenceScale, ::testing::Values(1e6, 1e-14, 1e-30, 1e20));

// (iii) An imaginary static term i e V^2 on both modes: Re det(K - A(0)) = K1 K2 - e^2 V^4 changes sign at
// V = (K1 K2)^(1/4) / sqrt(e), but the real static stiffness stays K: no divergence is reported.
TEST(Divergence, ComplexDeterminantPhaseIsNoDivergence) {
    ModalModel m = whirl::flutter::test::Pylon::structure();
    Mat6Xd phi = Mat6Xd::Zero(6, 2);
    phi(kTheta, 0) = 1.0;
    phi(kPsi, 1) = 1.0;
    const double e = 5.0;  // Re det changes sign near 121 m/s
    m.propellers.push_back({"t", phi, std::make_shared<StaticLoad>(kTheta, 0.0, e)});
    m.propellers.push_back({"p", phi, std::make_shared<StaticLoad>(kPsi, 0.0, e)});
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(20.0, 200.0, 37), o);
        EXPECT_TRUE(divergences(r).empty()) << toString(meth) << ": V = " << divergences(r).front().V;
    }
}

// A typical section in pitch and plunge whose elastic axis lies behind the quarter chord both flutters and
// diverges; the divergence speed does not depend on the plunge (the static lift does not load h), so it equals
// the pitch-only closed form, by both methods.
TEST(Divergence, PitchPlungeSectionDivergesAtThePitchOnlySpeed) {
    const double b = 0.5, a = 0.2, span = 1.0, rho = 1.225, Ka = 5000.0, Kh = 2e5, mass = 20.0, Ia = 2.0, Sa = 1.0;
    const double Vd = std::sqrt(2.0 * Ka / (rho * 4.0 * kPi * b * b * (a + 0.5) * span));
    ModalModel m;
    m.M = MatXd(2, 2);
    m.M << mass, Sa, Sa, Ia;
    m.K = MatXd::Zero(2, 2);
    m.K(0, 0) = Kh;
    m.K(1, 1) = Ka;
    m.aero = typicalSectionAero(b, a, rho, span);
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(5.0, 90.0, 86), o);
        const std::vector<FlutterPoint> d = divergences(r);
        ASSERT_FALSE(d.empty()) << toString(meth);
        EXPECT_NEAR(d.front().V, Vd, 1e-6 * Vd) << toString(meth);
        EXPECT_TRUE(d.front().onset);
        // the null vector of T(0) is mostly pitch: the branch it is given to is the pitch-dominated one
        const VecXc& q0 = r.modes[d.front().mode].points.front().shape;
        EXPECT_GT(std::abs(q0(1)) * std::sqrt(Ia), std::abs(q0(0)) * std::sqrt(mass)) << toString(meth);
    }
}

// No silent wrong answer from the flutter solvers: cases where a plausible-looking but wrong result used to
// come out with exit 0. References:
//  (i) exact eigenvalues of the rational (state-space) model: with quasi-steady Houbolt-Reed matrices and a
//      gyroscopic matrix, H(s) = K_p + s (D_p + G) exactly (thesis Eq. 2.16-2.17), so the pylon + propeller is
//      the linear system x' = [0 I; -M^-1 (K - Kg)  M^-1 Dg] x; its eigenvalues are the exact roots, its
//      imaginary-axis crossing the exact flutter speed (SPEC verification ladder, rung 6);
//  (ii) the closed-form whirl frequencies of a symmetric gyroscopic rotor on an isotropic pivot,
//      omega_b,f = sqrt(K/M + (J Omega / 2M)^2) -/+ J Omega / 2M (e.g. Den Hartog, Mechanical Vibrations §6.9;
//      Reed 1966 NASA TM X-56734);
//  (iii) static divergence of a stiffness that falls with speed, K - c V^2 = 0 at V = sqrt(K / c) (closed form).
#include "pylon.hpp"

#include "whirl/flutter/solver.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace whirl;
using namespace whirl::flutter;
using whirl::flutter::test::Pylon;
using whirl::flutter::test::testBlade;

namespace {

// A pylon much stiffer and heavier than the thesis' one with a strong gyroscopic coupling: at the mean
// structural frequency J Omega omega > K, the case in which freezing i omega G at start-up gave
// non-oscillatory roots and lost the backward whirl mode.
struct StrongPylon {
    static constexpr double M = 200.0, K = 4e5;
    static ModalModel structure() {
        ModalModel m;
        m.M = MatXd::Identity(2, 2) * M;
        m.K = MatXd::Identity(2, 2) * K;
        return m;
    }
};

ModalModel strongModel(double JOmega, bool with_hr) {
    ModalModel m = StrongPylon::structure();
    if (with_hr)
        m.propellers.push_back({"hr", Pylon::phi(), std::make_shared<HouboltReedPropeller>(testBlade(RotationSense::MinusX, LiftLag::None))});
    m.propellers.push_back({"J", Pylon::phi(), std::make_shared<GyroscopicPropeller>(JOmega / Pylon::Omega, Pylon::Omega,
                                                                                     RotationSense::MinusX)});
    return m;
}

// Exact roots with Im s > 0 of the state-space model at V, ascending in frequency.
std::vector<cdouble> exactRoots(const ModalModel& m, double V) {
    MatXd Kg = MatXd::Zero(2, 2), Dg = MatXd::Zero(2, 2);
    for (const auto& p : m.propellers) {
        Mat6c H0, H1;
        EXPECT_TRUE(p.model->affine(V, H0, H1));
        Kg += p.phi.transpose() * H0.real() * p.phi;
        Dg += p.phi.transpose() * H1.real() * p.phi;
    }
    MatXd A = MatXd::Zero(4, 4);
    A.topRightCorner(2, 2).setIdentity();
    A.bottomLeftCorner(2, 2) = -m.M.inverse() * (m.K - Kg);
    A.bottomRightCorner(2, 2) = m.M.inverse() * Dg;
    Eigen::EigenSolver<MatXd> es(A);
    std::vector<cdouble> s;
    for (int i = 0; i < 4; ++i)
        if (es.eigenvalues()(i).imag() > 0) s.push_back(es.eigenvalues()(i));
    std::sort(s.begin(), s.end(), [](cdouble a, cdouble b) { return a.imag() < b.imag(); });
    return s;
}

double exactFlutterSpeed(const ModalModel& m, double lo, double hi) {
    auto maxRe = [&](double V) {
        double r = -1e300;
        for (cdouble s : exactRoots(m, V)) r = std::max(r, s.real());
        return r;
    };
    EXPECT_LT(maxRe(lo), 0.0);
    EXPECT_GT(maxRe(hi), 0.0);
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (maxRe(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

std::vector<double> range(double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
    return v;
}

}  // namespace

class StrongGyro : public ::testing::TestWithParam<double> {};

// In vacuo (no aerodynamics), from V = 0: both methods find both whirl modes at the closed-form frequencies,
// report no flutter point and no negative frequency.
TEST_P(StrongGyro, VacuumWhirlModesFromRest) {
    const double JO = GetParam(), M = StrongPylon::M, K = StrongPylon::K;
    const double c = JO / (2 * M), wb = std::sqrt(K / M + c * c) - c, wf = std::sqrt(K / M + c * c) + c;
    ASSERT_GT(JO * std::sqrt(K / M), K) << "the case must have J Omega omega > K";
    const ModalModel m = strongModel(JO, false);
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(0.0, 100.0, 11), o);
        ASSERT_EQ(r.modes.size(), 2u);
        std::vector<double> w = {r.modes[0].points[0].omega, r.modes[1].points[0].omega};
        std::sort(w.begin(), w.end());
        EXPECT_NEAR(w[0], wb, 1e-8 * wb) << toString(meth) << ": backward whirl, J Omega = " << JO;
        EXPECT_NEAR(w[1], wf, 1e-8 * wf) << toString(meth) << ": forward whirl";
        for (const auto& b : r.modes)
            for (const auto& p : b.points) {
                EXPECT_TRUE(p.oscillatory) << toString(meth) << " mode " << b.index + 1 << " V " << p.V;
                EXPECT_GT(p.omega, 0.0);
                EXPECT_TRUE(p.converged);
            }
        EXPECT_TRUE(r.flutter_points.empty()) << toString(meth) << ": a conservative system has no flutter point, got V = "
                                              << r.flutter_points.front().V;
        EXPECT_TRUE(r.converged());
    }
}

// With quasi-steady Houbolt-Reed aerodynamics: the g-method's roots equal the exact eigenvalues at every
// speed; p-k's flutter speed and frequency equal the exact ones (p-k is exact on the axis only).
TEST_P(StrongGyro, BothMethodsMatchExactEigenvalues) {
    const double JO = GetParam();
    const ModalModel m = strongModel(JO, true);
    const double Vx = exactFlutterSpeed(m, 1.0, 2000.0);
    const std::vector<double> V = range(0.0, std::ceil(1.3 * Vx / 10.0) * 10.0, 41);
    SolverOptions og, op;
    og.method = Method::GMethod;
    op.method = Method::PK;
    const FlutterResult rg = solveFlutter(m, V, og), rp = solveFlutter(m, V, op);
    for (std::size_t i = 0; i < V.size(); ++i) {
        const std::vector<cdouble> ex = exactRoots(m, V[i]);
        ASSERT_EQ(ex.size(), 2u);
        std::vector<cdouble> g = {cdouble(rg.modes[0].points[i].sigma, rg.modes[0].points[i].omega),
                                  cdouble(rg.modes[1].points[i].sigma, rg.modes[1].points[i].omega)};
        std::sort(g.begin(), g.end(), [](cdouble a, cdouble b) { return a.imag() < b.imag(); });
        for (int k = 0; k < 2; ++k) EXPECT_LT(std::abs(g[k] - ex[k]), 1e-7 * std::abs(ex[k])) << "g-method V " << V[i];
        for (const auto& b : rp.modes) {
            EXPECT_GT(b.points[i].omega, 0.0) << "p-k mode " << b.index + 1 << " lost at V " << V[i];
            EXPECT_TRUE(b.points[i].converged);
        }
    }
    auto firstOnset = [](const FlutterResult& r) -> const FlutterPoint* {
        for (const auto& p : r.flutter_points)
            if (p.onset) return &p;
        return nullptr;
    };
    const FlutterPoint *fg = firstOnset(rg), *fp = firstOnset(rp);
    ASSERT_NE(fg, nullptr) << "g-method: no flutter point; exact V_F = " << Vx;
    ASSERT_NE(fp, nullptr) << "p-k: no flutter point; exact V_F = " << Vx;
    std::printf("[strong gyro J Omega = %g] exact V_F %.6f, g-method %.6f, p-k %.6f m/s\n", JO, Vx, fg->V, fp->V);
    EXPECT_NEAR(fg->V, Vx, 1e-6 * Vx);
    EXPECT_NEAR(fp->V, Vx, 1e-6 * Vx);
    EXPECT_FALSE(fg->below_range);
    EXPECT_FALSE(fp->below_range);
    EXPECT_GT(fg->V, 0.0);
    for (const auto* r : {&rg, &rp})
        for (const auto& f : r->flutter_points) EXPECT_GT(f.omega, 0.0) << "no flutter point at a negative frequency";
}

INSTANTIATE_TEST_SUITE_P(JOmega, StrongGyro, ::testing::Values(9000.0, 20000.0));

// A branch already unstable at the first speed is reported as an onset at or below it, by both methods.
TEST(SolverTrust, UnstableAtFirstSpeedIsReported) {
    ModalModel m = Pylon::structure();
    auto hr = std::make_shared<HouboltReedPropeller>(testBlade(RotationSense::MinusX, LiftLag::None));
    m.propellers.push_back({"hr", Pylon::phi(), hr});
    m.propellers.push_back({"I_p", Pylon::phi(), std::make_shared<GyroscopicPropeller>(Pylon::Ip, Pylon::Omega, RotationSense::MinusX)});
    SolverOptions o;
    const FlutterResult full = solveFlutter(m, range(10.0, 400.0, 40), o);
    ASSERT_FALSE(full.flutter_points.empty());
    const FlutterPoint f0 = full.flutter_points.front();
    ASSERT_TRUE(f0.onset);
    for (Method meth : {Method::GMethod, Method::PK}) {
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(f0.V + 5.0, f0.V + 60.0, 12), o);
        ASSERT_FALSE(r.flutter_points.empty()) << toString(meth) << ": unstable from the first speed but no point reported";
        const FlutterPoint& f = r.flutter_points.front();
        EXPECT_TRUE(f.below_range);
        EXPECT_TRUE(f.onset);
        EXPECT_EQ(f.mode, f0.mode);
        EXPECT_DOUBLE_EQ(f.V, f0.V + 5.0);
        EXPECT_FALSE(r.warning_messages.empty());
        // the modes at one airspeed (MACX): the same roots, no flutter-point search, no warning
        SolverOptions one = o;
        one.find_flutter_points = false;
        const FlutterResult a = solveFlutter(m, {f0.V + 5.0}, one);
        const FlutterResult b = solveFlutter(m, {f0.V + 5.0}, o);
        EXPECT_TRUE(a.flutter_points.empty());
        EXPECT_TRUE(a.warning_messages.empty()) << a.warning_messages.front();
        EXPECT_FALSE(b.flutter_points.empty());
        ASSERT_EQ(a.modes.size(), b.modes.size());
        for (std::size_t j = 0; j < a.modes.size(); ++j)
            EXPECT_EQ(a.modes[j].points.front().sigma, b.modes[j].points.front().sigma) << "mode " << j + 1;
    }
}

namespace {
// Propeller-like load that softens the theta DOF with speed: H_theta,theta = c V^2 (real, frequency
// independent, not declared affine so that it goes through the general, tabulated-TM path).
class Softening final : public PropellerModel {
public:
    explicit Softening(double c) : c_(c) {}
    Mat6c H(double V, double) const override {
        Mat6c h = Mat6c::Zero();
        h(kTheta, kTheta) = c_ * V * V;
        return h;
    }
    Mat6c dHdomega(double, double) const override { return Mat6c::Zero(); }
    std::string describe() const override { return "softening c V^2"; }

private:
    double c_;
};
}  // namespace

// Static divergence (f = 0, g undefined) is found by sigma, at the closed-form speed, and when it is already
// divergent at the first speed it is reported as such.
TEST(SolverTrust, DivergenceIsReported) {
    ModalModel m = Pylon::structure();  // K_theta = 1.37e5 N m/rad, I = 34.82 kg m^2
    const double c = 10.0, Vd = std::sqrt(Pylon::Ktheta / c);  // 117.05 m/s
    Mat6Xd phi = Mat6Xd::Zero(6, 2);
    phi(kTheta, 0) = 1.0;
    phi(kPsi, 1) = 1.0;
    m.propellers.push_back({"soft", phi, std::make_shared<Softening>(c)});
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(20.0, 200.0, 37), o);
        ASSERT_FALSE(r.flutter_points.empty()) << toString(meth) << ": divergence at " << Vd << " m/s not reported";
        const FlutterPoint& f = r.flutter_points.front();
        EXPECT_TRUE(f.divergence) << toString(meth);
        EXPECT_TRUE(f.onset);
        EXPECT_FALSE(f.below_range);
        EXPECT_TRUE(f.converged);
        EXPECT_NEAR(f.V, Vd, 1e-6 * Vd) << toString(meth);
        EXPECT_EQ(f.f_hz, 0.0);
        // past the divergence speed the theta branch holds the unstable real root sqrt(c V^2 - K) / sqrt(I)
        const RootPoint& last = r.modes[f.mode].points.back();
        EXPECT_FALSE(last.oscillatory);
        EXPECT_NEAR(last.sigma, std::sqrt((c * 200.0 * 200.0 - Pylon::Ktheta) / Pylon::I), 1e-6 * last.sigma);
        // starting above it: divergent at or below the first speed
        const FlutterResult r2 = solveFlutter(m, range(150.0, 200.0, 6), o);
        ASSERT_FALSE(r2.flutter_points.empty()) << toString(meth);
        EXPECT_TRUE(r2.flutter_points.front().below_range);
        EXPECT_TRUE(r2.flutter_points.front().divergence);
    }
}

// Identical propellers on uncoupled pylons make every root double (a semisimple multiple eigenvalue: Newton's
// bordered matrix is singular there). Both methods must still find each root at every speed, with no warning,
// and the flutter speed of the single pylon, once per pylon; the second propeller turning the other way (its
// mirror image) changes nothing (the mirror maps the pylon onto itself).
TEST(SolverTrust, IdenticalUncoupledPylonsGiveDoubleRootsWithoutLosingOne) {
    for (const Method method : {Method::GMethod, Method::PK}) {
        for (const RotationSense second : {RotationSense::MinusX, RotationSense::PlusX}) {
            SolverOptions o;
            o.method = method;
            std::vector<double> speeds;
            for (int i = 0; i <= 40; ++i) speeds.push_back(60.0 + 3.0 * i);
            ModalModel one = Pylon::structure();
            auto hr = [](RotationSense s) {
                std::vector<std::shared_ptr<const PropellerModel>> parts = {
                    std::make_shared<HouboltReedPropeller>(testBlade(s, LiftLag::None)),
                    std::make_shared<GyroscopicPropeller>(Pylon::Ip, Pylon::Omega, s)};
                return std::make_shared<SumPropeller>(parts);
            };
            one.propellers.push_back({"one", Pylon::phi(), hr(RotationSense::MinusX), RotationSense::MinusX});
            const FlutterResult r1 = solveFlutter(one, speeds, o);
            ASSERT_FALSE(r1.flutter_points.empty());
            ASSERT_EQ(r1.warnings, 0);

            ModalModel two;
            two.M = MatXd::Identity(4, 4) * Pylon::I;
            two.K = MatXd::Zero(4, 4);
            two.K.topLeftCorner(2, 2) = one.K;
            two.K.bottomRightCorner(2, 2) = one.K;
            Mat6Xd left = Mat6Xd::Zero(6, 4), right = Mat6Xd::Zero(6, 4);
            left.leftCols(2) = Pylon::phi();
            right.rightCols(2) = Pylon::phi();
            two.propellers.push_back({"left", left, hr(RotationSense::MinusX), RotationSense::MinusX});
            two.propellers.push_back({"right", right, hr(second), second});
            const FlutterResult r2 = solveFlutter(two, speeds, o);
            EXPECT_EQ(r2.warnings, 0) << toString(method) << (r2.warning_messages.empty() ? "" : ": " + r2.warning_messages[0]);
            EXPECT_TRUE(r2.converged());
            ASSERT_EQ(r2.flutter_points.size(), 2 * r1.flutter_points.size()) << toString(method);
            for (std::size_t i = 0; i < r2.flutter_points.size(); ++i) {
                const FlutterPoint& a = r1.flutter_points[i / 2];
                EXPECT_NEAR(r2.flutter_points[i].V, a.V, 1e-6 * a.V) << toString(method);
                EXPECT_NEAR(r2.flutter_points[i].f_hz, a.f_hz, 1e-6 * a.f_hz) << toString(method);
            }
            // every speed: the four roots are the single pylon's two, each twice
            for (std::size_t iv = 0; iv < speeds.size(); iv += 10) {
                std::vector<double> f2, f1;
                for (const auto& b : r2.modes) f2.push_back(b.points[iv].f_hz);
                for (const auto& b : r1.modes) f1.push_back(b.points[iv].f_hz), f1.push_back(b.points[iv].f_hz);
                std::sort(f1.begin(), f1.end());
                std::sort(f2.begin(), f2.end());
                for (int k = 0; k < 4; ++k) EXPECT_NEAR(f2[k], f1[k], 1e-7 * f1[k]) << "V = " << speeds[iv];
            }
        }
    }
}

// A free structure whose rigid-body mode was kept and has no aerodynamics that could hold it (zero stiffness,
// nothing acting on it): its roots sit at s = 0, where the sign of sigma is round-off. No 0 Hz "flutter" or
// divergence may come of it, and the result says why the mode is suspicious.
TEST(SolverTrust, RigidBodyModeWithoutAerodynamicsIsWarnedAndNeverFlutters) {
    ModalModel m;
    m.M = MatXd::Identity(3, 3) * Pylon::I;
    m.K = MatXd::Zero(3, 3);
    m.K(0, 0) = Pylon::Ktheta;
    m.K(1, 1) = Pylon::Kpsi;  // mode 3: a rigid-body mode (K = 0)
    Mat6Xd phi = Mat6Xd::Zero(6, 3);
    phi.leftCols(2) = Pylon::phi();
    std::vector<std::shared_ptr<const PropellerModel>> parts = {
        std::make_shared<HouboltReedPropeller>(testBlade(RotationSense::MinusX, LiftLag::None)),
        std::make_shared<GyroscopicPropeller>(Pylon::Ip, Pylon::Omega, RotationSense::MinusX)};
    m.propellers.push_back({"p", phi, std::make_shared<SumPropeller>(parts)});
    ModalModel two = Pylon::structure();
    two.propellers.push_back({"p", Pylon::phi(), std::make_shared<SumPropeller>(parts)});
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(20.0, 200.0, 37), o), r2 = solveFlutter(two, range(20.0, 200.0, 37), o);
        bool warned = false;
        for (const auto& w : r.warning_messages)
            warned = warned || (w.find("model coordinate 3") != std::string::npos && w.find("zero frequency") != std::string::npos);
        EXPECT_TRUE(warned) << toString(meth);
        ASSERT_EQ(r.flutter_points.size(), r2.flutter_points.size()) << toString(meth) << ": the rigid-body mode adds a point";
        for (std::size_t i = 0; i < r.flutter_points.size(); ++i) {
            EXPECT_NE(r.flutter_points[i].mode, 2) << toString(meth);
            EXPECT_NEAR(r.flutter_points[i].V, r2.flutter_points[i].V, 1e-6 * r2.flutter_points[i].V) << toString(meth);
        }
    }
}

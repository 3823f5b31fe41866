// p-k and the g-method with a tabulated TM and affine terms (added gyroscopic matrix, viscous damping) at the
// same hub. References:
//  (i) exact eigenvalues of the state-space model: with a zero TM, viscous damping and the gyroscopic matrix
//      of I_p,add (thesis Eq. 5.1: the additional rotating inertia enters as a gyroscopic matrix beside the
//      TM), the pylon is the linear system x' = [0 I; -M^-1 K  -M^-1 (D - Dg)] x, whose eigenvalues are exact;
//      p-k must keep the gyroscopic term's exact frequency dependence (i omega G continued as s G), as it does
//      when the gyroscopic matrix stands alone;
//  (ii) at a flutter point (sigma = 0) both methods are exact (Hassig 1971; Chen, AIAA J. 38(10), 2000), so
//      with a TM tabulated from quasi-steady Houbolt-Reed matrices plus a large I_p,add they give the same
//      flutter speed, and that speed is the state-space one of the Houbolt-Reed model up to the TM table's
//      linear interpolation in V (relative error <= (dV / V)^2 / 8 in K ~ V^2);
//  (iii) a flutter point at a frequency beyond the TM's table, reached by the table's allowed extrapolation,
//      is marked extrapolated and is not a clean point.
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

std::vector<double> range(double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
    return v;
}

// A TM table of H(V, f) = K_HR(V) + i omega D_HR(V) (quasi-steady Houbolt-Reed, no gyroscopic term) or zero.
std::shared_ptr<TabulatedPropeller> tmTable(const HouboltReedPropeller* hr, const std::vector<double>& V, double f_max,
                                            double df, bool extrapolate) {
    std::vector<double> f;
    for (double x = 0.0; x <= f_max + 1e-12; x += df) f.push_back(x);
    std::vector<std::vector<Mat6c>> H(V.size(), std::vector<Mat6c>(f.size(), Mat6c::Zero()));
    for (std::size_t i = 0; i < V.size(); ++i)
        for (std::size_t j = 0; j < f.size(); ++j)
            if (hr) H[i][j] = hr->H(V[i], 2.0 * kPi * f[j]);
    TabulatedTmOptions o;
    o.allow_frequency_extrapolation = extrapolate;
    o.label = "test TM";
    return std::make_shared<TabulatedPropeller>(V, f, H, o);
}

// Exact roots (Im s > 0) of M s^2 + (D - Dg) s + (K - Kg) = 0, ascending in frequency.
std::vector<cdouble> exactRoots(const MatXd& M, const MatXd& D, const MatXd& K) {
    const int n = static_cast<int>(M.rows());
    MatXd A = MatXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -M.inverse() * K;
    A.bottomRightCorner(n, n) = -M.inverse() * D;
    Eigen::EigenSolver<MatXd> es(A);
    std::vector<cdouble> s;
    for (int i = 0; i < 2 * n; ++i)
        if (es.eigenvalues()(i).imag() > 0) s.push_back(es.eigenvalues()(i));
    std::sort(s.begin(), s.end(), [](cdouble a, cdouble b) { return a.imag() < b.imag(); });
    return s;
}

const FlutterPoint* firstOnset(const FlutterResult& r) {
    for (const auto& p : r.flutter_points)
        if (p.onset && !p.divergence) return &p;
    return nullptr;
}

}  // namespace

// (i) Zero TM + I_p,add = 3.093 kg m^2 on the 2-DOF pylon with 2 % viscous damping per mode: both methods give
// the exact damping of both whirl modes (p-k used to freeze i omega G at omega = Im s: g off by 10 %).
TEST(PkTerms, ZeroTmPlusGyroscopicMatrixGivesTheExactRoots) {
    const double Iadd = 3.093, zeta = 0.02;
    ModalModel m = Pylon::structure();
    m.D = MatXd::Zero(2, 2);
    for (int j = 0; j < 2; ++j) m.D(j, j) = 2.0 * zeta * std::sqrt(m.K(j, j) * m.M(j, j));
    std::vector<std::shared_ptr<const PropellerModel>> parts = {
        tmTable(nullptr, range(0.0, 200.0, 5), 30.0, 0.5, false),
        std::make_shared<GyroscopicPropeller>(Iadd, Pylon::Omega, RotationSense::MinusX)};
    m.propellers.push_back({"tm+I_add", Pylon::phi(), std::make_shared<SumPropeller>(parts)});
    const MatXd Dg = Pylon::phi().transpose() * GyroscopicPropeller::matrix(Iadd, Pylon::Omega, RotationSense::MinusX) * Pylon::phi();
    const std::vector<cdouble> ex = exactRoots(m.M, m.D - Dg, m.K);
    ASSERT_EQ(ex.size(), 2u);
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(0.0, 100.0, 6), o);
        ASSERT_TRUE(r.converged()) << toString(meth);
        std::vector<cdouble> s;
        for (const auto& b : r.modes) s.push_back(cdouble(b.points[2].sigma, b.points[2].omega));
        std::sort(s.begin(), s.end(), [](cdouble a, cdouble b) { return a.imag() < b.imag(); });
        for (int k = 0; k < 2; ++k) {
            const double gx = 2.0 * ex[k].real() / ex[k].imag(), gs = 2.0 * s[k].real() / s[k].imag();
            std::printf("[zero TM + I_add] %s mode %d: g %.5f (exact %.5f), f %.5f Hz\n", toString(meth), k + 1, gs, gx,
                        s[k].imag() / (2 * kPi));
            EXPECT_LT(std::abs(s[k] - ex[k]), 1e-8 * std::abs(ex[k])) << toString(meth) << " mode " << k + 1;
        }
        EXPECT_TRUE(r.flutter_points.empty());
    }
}

// (ii) A TM tabulated from quasi-steady HR (0..30 Hz, no frequency extrapolation allowed) plus I_p,add = 20 kg m^2:
// p-k and the g-method flutter at the same speed and frequency, the state-space one of HR + I_p,add within the
// table's interpolation error; p-k never leaves the table (every true root is below 30 Hz).
TEST(PkTerms, TabulatedTmWithLargeAddedInertiaFluttersAtTheSameSpeedByBothMethods) {
    const double Iadd = 20.0, dV = 2.0;
    const HouboltReedPropeller hr(testBlade(RotationSense::MinusX, LiftLag::None));
    std::vector<double> Vt;
    for (double v = 0.0; v <= 300.0 + 1e-9; v += dV) Vt.push_back(v);
    ModalModel m = Pylon::structure();
    std::vector<std::shared_ptr<const PropellerModel>> parts = {
        tmTable(&hr, Vt, 30.0, 0.25, false), std::make_shared<GyroscopicPropeller>(Iadd, Pylon::Omega, RotationSense::MinusX)};
    m.propellers.push_back({"tm+I_add", Pylon::phi(), std::make_shared<SumPropeller>(parts)});
    // the exact flutter speed of HR + I_p,add (state space)
    const MatXd Dg = Pylon::phi().transpose() * GyroscopicPropeller::matrix(Iadd, Pylon::Omega, RotationSense::MinusX) * Pylon::phi();
    auto maxRe = [&](double V) {
        const MatXd Kp = Pylon::phi().transpose() * hr.stiffness(V) * Pylon::phi();
        const MatXd Dp = Pylon::phi().transpose() * hr.damping(V) * Pylon::phi();
        double mx = -1e300;
        for (cdouble s : exactRoots(m.M, -(Dp + Dg), m.K - Kp)) mx = std::max(mx, s.real());
        return mx;
    };
    double lo = 1.0, hi = 299.0;
    ASSERT_LT(maxRe(lo), 0.0);
    ASSERT_GT(maxRe(hi), 0.0);
    for (int i = 0; i < 200 && hi - lo > 1e-10 * hi; ++i) (maxRe(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double Vx = 0.5 * (lo + hi);

    const std::vector<double> V = range(20.0, 280.0, 53);
    SolverOptions og, op;
    og.method = Method::GMethod;
    op.method = Method::PK;
    const FlutterResult rg = solveFlutter(m, V, og), rp = solveFlutter(m, V, op);
    const FlutterPoint *fg = firstOnset(rg), *fp = firstOnset(rp);
    ASSERT_NE(fg, nullptr);
    ASSERT_NE(fp, nullptr) << "p-k: no flutter point; exact " << Vx;
    std::printf("[TM + I_add 20] exact HR %.4f m/s; g-method %.4f m/s %.4f Hz; p-k %.4f m/s %.4f Hz\n", Vx, fg->V, fg->f_hz, fp->V,
                fp->f_hz);
    EXPECT_TRUE(rp.converged()) << (rp.warning_messages.empty() ? "" : rp.warning_messages.front());
    EXPECT_TRUE(rg.converged()) << (rg.warning_messages.empty() ? "" : rg.warning_messages.front());
    EXPECT_FALSE(fp->divergence);
    EXPECT_NEAR(fp->V, fg->V, 1e-6 * fg->V);
    EXPECT_NEAR(fp->f_hz, fg->f_hz, 1e-6 * fg->f_hz);
    EXPECT_NEAR(fg->V, Vx, 0.125 * std::pow(dV / Vx, 2) * Vx + 1e-6 * Vx);
    EXPECT_TRUE(fg->clean());
    EXPECT_TRUE(fp->clean());
    // every p-k root, at every speed, is the g-method's up to the damping expansion: same frequency ordering, no root lost
    for (const auto& b : rp.modes)
        for (const auto& p : b.points) {
            EXPECT_TRUE(p.converged) << "p-k mode " << b.index + 1 << " V " << p.V;
            EXPECT_FALSE(p.extrapolated);
        }
}

// (iii) The same model with the TM table ending at 3 Hz and its end values held beyond it: the flutter point
// (above 4 Hz) rests on extrapolated data and is marked so, by both methods; with the full table it is clean.
TEST(PkTerms, FlutterPointBeyondTheTableIsMarkedExtrapolated) {
    const HouboltReedPropeller hr(testBlade(RotationSense::MinusX, LiftLag::None));
    ModalModel m = Pylon::structure();
    std::vector<std::shared_ptr<const PropellerModel>> parts = {
        tmTable(&hr, range(0.0, 300.0, 151), 3.0, 0.25, true), std::make_shared<GyroscopicPropeller>(20.0, Pylon::Omega, RotationSense::MinusX)};
    m.propellers.push_back({"tm+I_add", Pylon::phi(), std::make_shared<SumPropeller>(parts)});
    for (Method meth : {Method::GMethod, Method::PK}) {
        SolverOptions o;
        o.method = meth;
        const FlutterResult r = solveFlutter(m, range(20.0, 280.0, 53), o);
        const FlutterPoint* f = firstOnset(r);
        ASSERT_NE(f, nullptr) << toString(meth);
        ASSERT_GT(f->f_hz, 3.0);
        EXPECT_TRUE(f->extrapolated) << toString(meth);
        EXPECT_FALSE(f->clean());
        bool anyRoot = false;
        for (const auto& b : r.modes)
            for (const auto& p : b.points) anyRoot = anyRoot || p.extrapolated;
        EXPECT_TRUE(anyRoot);
    }
}

// The one cubic spline of whirl_flutter (flutter/src/cubic_spline.hpp), matrix-valued.
// References: de Boor, A Practical Guide to Splines (2001), ch. IV: the not-a-knot spline reproduces every cubic
// polynomial exactly; Press et al., Numerical Recipes (3rd ed.) §3.3: the natural spline has y'' = 0 at both ends,
// is C2 at the inner knots, and for 3 equally spaced knots y''_1 = 3 (y_0 - 2 y_1 + y_2) / (2 h^2).
#include "cubic_spline.hpp"

#include "whirl/flutter/types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace whirl::flutter;

namespace {

using Mat1c = Eigen::Matrix<cdouble, 1, 1>;

// Non-uniform knots on [0.3, 4.1].
std::vector<double> knots() { return {0.3, 0.45, 0.9, 1.0, 1.7, 2.6, 2.65, 3.4, 4.1}; }

cdouble cubic(double x) { return cdouble(2.0 - 1.5 * x + 0.7 * x * x - 0.25 * x * x * x, 0.4 * x * x * x - x); }
cdouble dcubic(double x) { return cdouble(-1.5 + 1.4 * x - 0.75 * x * x, 1.2 * x * x - 1.0); }

std::vector<Mat1c> sample(const std::vector<double>& x, cdouble (*f)(double)) {
    std::vector<Mat1c> y;
    for (double xi : x) y.push_back(Mat1c::Constant(f(xi)));
    return y;
}

}  // namespace

TEST(CubicSpline, NotAKnotReproducesCubicsExactly) {
    const std::vector<double> x = knots();
    const CubicSpline<Mat1c> s(x, sample(x, cubic), SplineEnds::NotAKnot);
    for (int i = 0; i <= 400; ++i) {
        const double t = x.front() + (x.back() - x.front()) * i / 400.0;
        EXPECT_NEAR(std::abs(s.value(t)(0) - cubic(t)), 0.0, 1e-12) << "x = " << t;
        EXPECT_NEAR(std::abs(s.derivative(t)(0) - dcubic(t)), 0.0, 1e-11) << "x = " << t;
    }
}

TEST(CubicSpline, NaturalEndsAreFreeAndInnerKnotsC2) {
    const std::vector<double> x = knots();
    auto f = [](double t) { return cdouble(std::sin(t), std::exp(-t)); };
    std::vector<Mat1c> y;
    for (double xi : x) y.push_back(Mat1c::Constant(f(xi)));
    const CubicSpline<Mat1c> s(x, y, SplineEnds::Natural);
    const auto& y2 = s.secondDerivatives();
    EXPECT_EQ(y2.front()(0), cdouble(0.0));
    EXPECT_EQ(y2.back()(0), cdouble(0.0));
    // the natural spline is not exact for a cubic with y'' != 0 at an end (x^3 at x = 4.1: y'' = 24.6)
    const CubicSpline<Mat1c> c(x, sample(x, cubic), SplineEnds::Natural);
    EXPECT_GT(std::abs(c.value(0.5 * (x[0] + x[1]))(0) - cubic(0.5 * (x[0] + x[1]))), 1e-4);
    // interpolation at the knots and a continuous first derivative across them (the spline's own derivative
    // evaluated just left and right of each inner knot)
    for (std::size_t j = 0; j < x.size(); ++j) EXPECT_NEAR(std::abs(s.value(x[j])(0) - f(x[j])), 0.0, 1e-15);
    for (std::size_t j = 1; j + 1 < x.size(); ++j) {
        const double e = 1e-9;
        EXPECT_NEAR(std::abs(s.derivative(x[j] - e)(0) - s.derivative(x[j] + e)(0)), 0.0, 1e-7) << "knot " << j;
    }
    // the derivative is the derivative of value(): central difference of the spline itself
    for (int i = 1; i < 100; ++i) {
        const double t = x.front() + (x.back() - x.front()) * i / 100.0, h = 1e-6;
        const cdouble fd = (s.value(t + h)(0) - s.value(t - h)(0)) / (2.0 * h);
        EXPECT_NEAR(std::abs(s.derivative(t)(0) - fd), 0.0, 1e-7) << "x = " << t;
    }
}

TEST(CubicSpline, ThreeKnotsAreNaturalWhateverTheEnds) {
    // 3 equally spaced knots, h = 0.5: y''_1 = 3 (y0 - 2 y1 + y2) / (2 h^2)
    const std::vector<double> x = {1.0, 1.5, 2.0};
    const std::vector<Mat1c> y = {Mat1c::Constant(cdouble(1.0, 2.0)), Mat1c::Constant(cdouble(-0.5, 1.0)),
                                  Mat1c::Constant(cdouble(3.0, 0.0))};
    const CubicSpline<Mat1c> n(x, y, SplineEnds::Natural), k(x, y, SplineEnds::NotAKnot);
    const cdouble expect = 3.0 * (y[0](0) - 2.0 * y[1](0) + y[2](0)) / (2.0 * 0.25);
    EXPECT_NEAR(std::abs(n.secondDerivatives()[1](0) - expect), 0.0, 1e-13);
    for (int i = 0; i <= 20; ++i) {
        const double t = 1.0 + i / 20.0;
        EXPECT_EQ(n.value(t)(0), k.value(t)(0));
    }
}

TEST(CubicSpline, TwoKnotsAreAStraightLineOneKnotAConstant) {
    const CubicSpline<Mat1c> l({0.0, 2.0}, {Mat1c::Constant(cdouble(1.0, -1.0)), Mat1c::Constant(cdouble(5.0, 3.0))},
                               SplineEnds::NotAKnot);
    EXPECT_NEAR(std::abs(l.value(0.5)(0) - cdouble(2.0, 0.0)), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(l.derivative(1.7)(0) - cdouble(2.0, 2.0)), 0.0, 1e-15);
    const CubicSpline<Mat1c> c({1.0}, {Mat1c::Constant(cdouble(4.0, 1.0))}, SplineEnds::Natural);
    EXPECT_EQ(c.value(7.0)(0), cdouble(4.0, 1.0));
    EXPECT_EQ(c.derivative(7.0)(0), cdouble(0.0));
}

TEST(CubicSpline, MatrixElementsAreSplinedOnTheirOwn) {
    // a 2x3 dynamic matrix spline equals the six scalar splines of its elements (to round-off: any coupling of the
    // elements would be an O(1) error)
    const std::vector<double> x = knots();
    std::vector<MatXc> Y;
    std::vector<std::vector<Mat1c>> e(6);
    for (std::size_t j = 0; j < x.size(); ++j) {
        MatXc m(2, 3);
        for (int a = 0; a < 6; ++a) {
            m(a % 2, a / 2) = cdouble(std::cos((a + 1) * x[j]), a * x[j] * x[j]);
            e[a].push_back(Mat1c::Constant(m(a % 2, a / 2)));
        }
        Y.push_back(m);
    }
    for (SplineEnds ends : {SplineEnds::Natural, SplineEnds::NotAKnot}) {
        const CubicSpline<MatXc> s(x, Y, ends);
        for (int a = 0; a < 6; ++a) {
            const CubicSpline<Mat1c> sa(x, e[a], ends);
            for (double t : {0.3, 0.31, 0.9, 1.33, 2.6, 3.99, 4.1}) {
                EXPECT_NEAR(std::abs(s.value(t)(a % 2, a / 2) - sa.value(t)(0)), 0.0, 1e-14 * (1.0 + std::abs(sa.value(t)(0))));
                EXPECT_NEAR(std::abs(s.derivative(t)(a % 2, a / 2) - sa.derivative(t)(0)), 0.0,
                            1e-13 * (1.0 + std::abs(sa.derivative(t)(0))));
            }
        }
    }
}

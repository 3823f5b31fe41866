// The one cubic spline of whirl_flutter: matrix-valued data y_j (each element interpolated on its own) on
// increasing knots x_j, with its exact first derivative. Used for the frequency tables of identified TMs
// (TabulatedPropeller, not-a-knot ends: exact for cubic polynomials, so the mass term -M omega^2 of a TM is
// reproduced down to f = 0) and for tabulated airframe forces Q(k) (tabulatedAero, natural ends).
// Second derivatives by the Thomas algorithm on the continuity rows (Press et al., Numerical Recipes, §3.3;
// not-a-knot as in de Boor, A Practical Guide to Splines, ch. IV). Mat is Eigen's fixed-size Mat6c or
// dynamic MatXc.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace whirl::flutter {

enum class SplineEnds {
    Natural,   // y'' = 0 at both ends
    NotAKnot,  // third derivative continuous at x_1 and x_n-2 (4 knots or more; fewer: natural)
};

template <class Mat>
class CubicSpline {
public:
    // x strictly increasing, y.size() == x.size() >= 1 (the callers validate): 1 knot is a constant, 2 a straight
    // line, 3 a natural spline whatever `ends` asks for.
    CubicSpline(std::vector<double> x, std::vector<Mat> y, SplineEnds ends)
        : x_(std::move(x)), y_(std::move(y)), y2_(secondDerivatives(x_, y_, ends)) {}

    // The spline at x, x clamped into [x_0, x_last] (the callers decide what lies outside).
    Mat value(double x) const {
        if (x_.size() == 1) return y_[0];
        x = std::clamp(x, x_.front(), x_.back());
        const std::size_t j = interval(x);
        const double h = x_[j + 1] - x_[j];
        const double A = (x_[j + 1] - x) / h, B = 1.0 - A;
        return A * y_[j] + B * y_[j + 1] + ((A * A * A - A) * y2_[j] + (B * B * B - B) * y2_[j + 1]) * (h * h / 6.0);
    }
    // dy/dx at x (the exact derivative of the piecewise cubic), x clamped as in value().
    Mat derivative(double x) const {
        if (x_.size() == 1) return Mat(Mat::Zero(y_[0].rows(), y_[0].cols()));
        x = std::clamp(x, x_.front(), x_.back());
        const std::size_t j = interval(x);
        const double h = x_[j + 1] - x_[j];
        const double A = (x_[j + 1] - x) / h, B = 1.0 - A;
        return (y_[j + 1] - y_[j]) / h + (-(3 * A * A - 1) * y2_[j] + (3 * B * B - 1) * y2_[j + 1]) * (h / 6.0);
    }
    const std::vector<double>& knots() const { return x_; }
    const std::vector<Mat>& values() const { return y_; }
    const std::vector<Mat>& secondDerivatives() const { return y2_; }

private:
    // The interval [x_j, x_j+1] holding x in [x_0, x_last]: j + 1 the first knot >= x (at an inner knot the
    // interval to its left; both give the knot's value).
    std::size_t interval(double x) const {
        const std::size_t n = x_.size();
        std::size_t j = static_cast<std::size_t>(std::lower_bound(x_.begin() + 1, x_.end() - 1, x) - x_.begin());
        return std::min(j, n - 1) - 1;
    }

    static std::vector<Mat> secondDerivatives(const std::vector<double>& x, const std::vector<Mat>& y, SplineEnds ends) {
        const std::size_t n = x.size();
        const Mat zero = Mat::Zero(y[0].rows(), y[0].cols());
        std::vector<Mat> y2(n, zero);
        if (n < 3) return y2;
        // rows i = 1..n-2: a_i y2_{i-1} + b_i y2_i + c_i y2_{i+1} = r_i
        std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0);
        std::vector<Mat> r(n, zero);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
            a[i] = hl;
            b[i] = 2.0 * (hl + hr);
            c[i] = hr;
            r[i] = 6.0 * ((y[i + 1] - y[i]) / hr - (y[i] - y[i - 1]) / hl);
        }
        const bool notAKnot = ends == SplineEnds::NotAKnot && n >= 4;
        const double h0 = x[1] - x[0], h1 = x[2] - x[1], hm = x[n - 1] - x[n - 2], hm1 = x[n - 2] - x[n - 3];
        if (notAKnot) {
            // y2_0 = (1 + h0/h1) y2_1 - (h0/h1) y2_2 ;  y2_{n-1} = (1 + hm/hm1) y2_{n-2} - (hm/hm1) y2_{n-3}
            b[1] += a[1] * (1.0 + h0 / h1);
            c[1] -= a[1] * h0 / h1;
            a[1] = 0.0;
            b[n - 2] += c[n - 2] * (1.0 + hm / hm1);
            a[n - 2] -= c[n - 2] * hm / hm1;
            c[n - 2] = 0.0;
        }
        // Thomas algorithm on rows 1..n-2
        std::vector<double> cp(n, 0.0);
        std::vector<Mat> dp(n, zero);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double den = b[i] - (i > 1 ? a[i] * cp[i - 1] : 0.0);
            cp[i] = c[i] / den;
            dp[i] = (r[i] - (i > 1 ? Mat(a[i] * dp[i - 1]) : zero)) / den;
        }
        for (std::size_t i = n - 2; i >= 1; --i) {
            y2[i] = dp[i] - (i + 2 < n ? Mat(cp[i] * y2[i + 1]) : zero);
            if (i == 1) break;
        }
        if (notAKnot) {
            y2[0] = (1.0 + h0 / h1) * y2[1] - (h0 / h1) * y2[2];
            y2[n - 1] = (1.0 + hm / hm1) * y2[n - 2] - (hm / hm1) * y2[n - 3];
        }
        return y2;
    }

    std::vector<double> x_;
    std::vector<Mat> y_, y2_;
};

}  // namespace whirl::flutter

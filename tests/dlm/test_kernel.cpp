// Internal closed forms of the doublet-lattice kernel (dlm/src/kernel.hpp) against direct quadrature.
// References: the kernel integrals I1, I2 are those of Rodden, Giesing & Kalman (1971, AGARD-CP-80-71,
// eqs 7-8) / Rodden, Taylor & McIntosh (1998, J. Aircraft 35(5), eqs 9-13); the Desmarais (1982, AIAA
// Paper 82-0687) exponential fit of 1 - u/sqrt(1+u^2) is good to about 1e-4; in I2 the fit enters multiplied
// by k1^2 (the k1^2 J0 term), so the tolerance is 1e-4 max(1, k1^2) (observed: 1.3e-4 at k1 = 2).
// The spanwise integrals are exact for quartic numerators, so they must match quadrature to ~1e-10.
#include "kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

using whirl::dlm::detail::cdouble;

namespace {

// composite Gauss-Legendre (8 points) on [a, b] with n panels
cdouble gauss(const std::function<cdouble(double)>& f, double a, double b, int n) {
    static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
    static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    cdouble s = 0.0;
    const double h = (b - a) / n;
    for (int p = 0; p < n; ++p) {
        const double m = a + (p + 0.5) * h;
        for (int i = 0; i < 8; ++i) s += w[i] * f(m + 0.5 * h * x[i]);
    }
    return 0.5 * h * s;
}

}  // namespace

TEST(DlmKernel, DesmaraisIntegralsMatchQuadrature) {
    for (double u1 : {-5.0, -1.0, -0.2, 0.0, 0.3, 1.0, 4.0}) {
        for (double k1 : {0.0, 0.1, 0.5, 2.0}) {
            cdouble I1, I2;
            whirl::dlm::detail::kernelIntegrals(u1, k1, I1, I2);
            // substitute u = u1 + tan(theta)-like map: integrate to a large upper limit, tail ~ 1/(2 U^2)
            const double U = 400.0;
            auto f1 = [&](double u) { return std::exp(cdouble(0.0, -k1 * u)) / std::pow(1.0 + u * u, 1.5); };
            auto f2 = [&](double u) { return std::exp(cdouble(0.0, -k1 * u)) / std::pow(1.0 + u * u, 2.5); };
            const cdouble q1 = gauss(f1, u1, U, 20000), q2 = gauss(f2, u1, U, 20000);
            EXPECT_LT(std::abs(I1 - q1), 1e-4) << "u1 " << u1 << " k1 " << k1 << " I1 " << I1 << " quad " << q1;
            EXPECT_LT(std::abs(I2 - q2), 1e-4 * std::max(1.0, k1 * k1)) << "u1 " << u1 << " k1 " << k1 << " I2 " << I2 << " quad " << q2;
        }
    }
}

TEST(DlmKernel, SpanwiseIntegralsExactForQuartics) {
    const cdouble c1[5] = {{0.3, -0.1}, {0.7, 0.2}, {-1.1, 0.4}, {0.5, -0.3}, {0.9, 0.05}};
    const cdouble c2[5] = {{-0.2, 0.6}, {0.4, 0.1}, {0.8, -0.7}, {-0.6, 0.2}, {0.3, 0.3}};
    const double e = 0.7;
    for (const auto& point : {std::pair{0.2, 0.5}, {1.5, 0.05}, {-2.0, 1.0}, {0.0, 0.01}, {0.69, 0.3}, {3.0, -0.4}}) {
        const double yb = point.first, zb = point.second;  // not a structured binding: the lambda captures them
        auto poly = [](const cdouble* c, double x) {
            return c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * c[4])));
        };
        auto f = [&](double eta) {
            const double d = (yb - eta) * (yb - eta) + zb * zb;
            return poly(c1, eta) / d + poly(c2, eta) / (d * d);
        };
        const cdouble q = gauss(f, -e, e, 4000);
        const cdouble cf = whirl::dlm::detail::spanwiseIntegral(c1, c2, yb, zb, e, false);
        EXPECT_LT(std::abs(cf - q), 1e-9 * std::max(1.0, std::abs(q))) << yb << " " << zb << " " << cf << " " << q;
    }
    // planar, receiving point off the line: ordinary integral
    for (double yb : {1.2, -3.0}) {
        auto f = [&](double eta) {
            const double d = (yb - eta) * (yb - eta);
            return (c1[0] + eta * (c1[1] + eta * (c1[2] + eta * (c1[3] + eta * c1[4])))) / d;
        };
        const cdouble q = gauss(f, -e, e, 4000);
        const cdouble cf = whirl::dlm::detail::spanwiseIntegral(c1, c2, yb, 0.0, e, true);
        EXPECT_LT(std::abs(cf - q), 1e-10 * std::abs(q));
    }
}

// Rodden et al. (1998) replace the kernel numerators by quartics through 5 points of the doublet line; for
// receiving points a few box widths away, off the box plane (non-planar terms active) and at different
// dihedral, this must agree with Gauss quadrature of the exact numerators to the accuracy of quartic
// interpolation (observed 2.2e-4 relative at worst; tolerance 1e-3).
TEST(DlmKernel, QuarticMatchesQuadratureOfExactNumerators) {
    using whirl::dlm::detail::SendingLine;
    const double e = 0.25;
    const SendingLine s{0.1, 0.0, 0.0, e, 1.0, 0.0, 0.3, 0.2};  // midpoint at x = 0.1, sweep tan = 0.3, chord 0.2
    struct Case { double x, y, z, gr; };
    double worst = 0.0;
    for (const Case c : {Case{0.8, 0.3, 0.5, 0.0}, Case{1.5, -0.6, 0.2, 0.4}, Case{-0.7, 0.9, -0.6, 1.2}, Case{0.3, 1.4, 0.05, 0.0},
                         Case{2.0, 0.0, 1.0, 1.5707963267948966}}) {
        for (double mach : {0.0, 0.6}) {
            for (double kappa : {0.5, 3.0}) {
                const double cg = std::cos(c.gr), sg = std::sin(c.gr);
                const cdouble D = whirl::dlm::detail::incrementalInfluence(s, c.x, c.y, c.z, cg, sg, kappa, mach);
                auto f = [&](double eta) {
                    cdouble P1, P2;
                    const double y0 = c.y - eta, z0 = c.z;
                    whirl::dlm::detail::incrementalNumerators(c.x - s.xm - eta * s.tan_sweep, y0, z0, cg, -sg, kappa, mach, P1, P2);
                    const double r2 = y0 * y0 + z0 * z0;
                    return P1 / r2 + P2 / (r2 * r2);
                };
                const cdouble q = -s.chord / (8.0 * 3.14159265358979323846) * gauss(f, -e, e, 400);
                worst = std::max(worst, std::abs(D - q) / std::abs(q));
                EXPECT_LT(std::abs(D - q), 1e-3 * std::abs(q)) << c.x << " " << c.y << " " << c.z << " M " << mach << " kappa " << kappa
                                                               << ": " << D << " vs " << q;
            }
        }
    }
    std::printf("quartic vs quadrature: worst relative difference %.2e\n", worst);
}

// Bracketed scalar roots by Boost.Math's TOMS 748 (see roots.hpp).
#include "whirl/roots.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>

namespace whirl {

namespace {
bool opposite(double fa, double fb) { return (fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0); }
}  // namespace

RootResult findRoot(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                    const RootOptions& opt) {
    RootResult r;
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(fa) || !std::isfinite(fb)) {
        r.message = fmt::format("non-finite bracket [{:g}, {:g}] or residuals ({:g}, {:g})", a, b, fa, fb);
        return r;
    }
    if (fa == 0.0 || fb == 0.0) {
        r.x = fa == 0.0 ? a : b;
        r.bracketed = r.converged = true;
        return r;
    }
    if (!opposite(fa, fb)) {
        r.x = std::abs(fa) < std::abs(fb) ? a : b;
        r.residual = std::abs(fa) < std::abs(fb) ? fa : fb;
        r.bracket = std::abs(b - a);
        r.message = fmt::format("no sign change in [{:g}, {:g}] (f = {:g}, {:g})", a, b, fa, fb);
        return r;
    }
    if (a > b) {
        std::swap(a, b);
        std::swap(fa, fb);
    }
    r.bracketed = true;
    bool nonfinite = false;
    double xbad = 0.0;
    // an exception of f is an error of the caller's evaluation, not a "no root": it leaves the solver and is
    // rethrown unchanged (only Boost's own errors become a result with a message)
    std::exception_ptr thrown;
    auto g = [&](double x) {
        double y;
        try {
            y = f(x);
        } catch (...) {
            thrown = std::current_exception();
            throw;
        }
        if (!std::isfinite(y)) {
            nonfinite = true;
            xbad = x;
            return 0.0;  // stops the solver; reported below
        }
        return y;
    };
    auto tol = [&](double x, double y) {
        return std::abs(x - y) <= opt.x_tol_abs + opt.x_tol_rel * std::max(std::abs(x), std::abs(y));
    };
    std::uintmax_t it = static_cast<std::uintmax_t>(std::max(opt.max_iterations, 1));
    std::pair<double, double> ab{a, b};
    try {
        ab = boost::math::tools::toms748_solve(g, a, b, fa, fb, tol, it);
    } catch (const std::exception& e) {
        if (thrown) std::rethrow_exception(thrown);
        r.message = e.what();
        return r;
    } catch (...) {
        if (thrown) std::rethrow_exception(thrown);
        throw;
    }
    r.iterations = static_cast<int>(it);
    if (nonfinite) {
        r.x = xbad;
        r.message = fmt::format("non-finite residual at x = {:g}", xbad);
        return r;
    }
    r.bracket = std::abs(ab.second - ab.first);
    const double x = 0.5 * (ab.first + ab.second);
    r.x = x;
    r.residual = f(x);
    const double ftol = opt.f_tol >= 0.0 ? opt.f_tol : std::max(std::abs(fa), std::abs(fb));
    const bool small_bracket = tol(ab.first, ab.second);
    const bool small_residual = std::isfinite(r.residual) && std::abs(r.residual) <= ftol;
    r.converged = small_bracket && small_residual;
    if (!small_bracket)
        r.message = fmt::format("bracket {:g} still above the tolerance after {} iterations", r.bracket, r.iterations);
    else if (!small_residual)
        r.message = fmt::format("bracket closed on a sign change with residual {:g} (tolerance {:g}): a pole or a jump, "
                                "not a root",
                                r.residual, ftol);
    return r;
}

RootResult findRootFrom(const std::function<double(double)>& f, double x0, double dx, double lo, double hi,
                        const RootOptions& opt, double grow, int max_expansions) {
    RootResult r;
    double a = std::clamp(x0, lo, hi), fa = f(a);
    int evals = 1;
    if (!std::isfinite(fa)) {
        r.x = a;
        r.message = fmt::format("non-finite residual at x = {:g}", a);
        return r;
    }
    if (fa == 0.0) {
        r.x = a;
        r.bracketed = r.converged = true;
        r.iterations = evals;
        return r;
    }
    double h = dx;
    for (int k = 0; k < max_expansions; ++k) {
        double b = a + h;
        bool last = false;
        if (b > hi) { b = hi; last = true; }
        if (b < lo) { b = lo; last = true; }
        if (b == a) break;
        const double fb = f(b);
        ++evals;
        if (!std::isfinite(fb)) {
            r.x = b;
            r.message = fmt::format("non-finite residual at x = {:g}", b);
            return r;
        }
        if (fb == 0.0 || opposite(fa, fb)) {
            RootResult s = findRoot(f, a, b, fa, fb, opt);
            s.iterations += evals;
            return s;
        }
        // keep moving in the direction where |f| decreases; turn round once if it grows from the start
        if (k == 0 && std::abs(fb) > std::abs(fa) && std::abs(fb - fa) > 0.0) {
            h = -h;
            continue;
        }
        a = b;
        fa = fb;
        h *= grow;
        if (last) break;
    }
    r.x = a;
    r.residual = fa;
    r.iterations = evals;
    r.message = fmt::format("no sign change found in [{:g}, {:g}] from x0 = {:g}", lo, hi, x0);
    return r;
}

}  // namespace whirl

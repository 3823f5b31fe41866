// One bracketed scalar root finder for all of Whirl (trim pitch, flutter crossings, map boundaries,
// the inflow of an annulus): Alefeld, Potra & Shi's algorithm 748 (ACM TOMS 21(3), 1995) as
// implemented by Boost.Math (boost::math::tools::toms748_solve), with a bracket search and a status
// that callers put into their outputs. A root is "converged" only when the bracket is below the
// tolerance AND the residual is small: a sign change across a pole is not a root.
#pragma once

#include <functional>
#include <string>

namespace whirl {

struct RootResult {
    double x = 0.0;          // best estimate of the root
    double residual = 0.0;   // f(x)
    double bracket = 0.0;    // width of the final bracket (|b - a|)
    int iterations = 0;      // function evaluations used by the solver
    bool bracketed = false;  // a sign change was found
    bool converged = false;  // bracket <= x_tol(x) and |f(x)| <= f_tol
    std::string message;     // why not converged (empty when converged)
};

struct RootOptions {
    double x_tol_rel = 1e-12;  // relative bracket tolerance (on max(|a|, |b|))
    double x_tol_abs = 0.0;    // absolute bracket tolerance (added)
    double f_tol = -1.0;       // residual tolerance; < 0: accept any |f| that is not larger than at the bracket ends
    int max_iterations = 100;
};

// Root of f in [a, b] with f(a) and f(b) of opposite sign (fa, fb given: no re-evaluation).
// A zero at an end point is returned at once. Without a sign change: bracketed = false.
// An exception thrown by f propagates to the caller unchanged (both functions): a failed evaluation is never
// a root, and no estimate is returned for it.
RootResult findRoot(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                    const RootOptions& opt = {});

// Bracket search then findRoot: starting at x0 with step dx (sign of dx: first direction), steps grow by
// `grow` while the sign of f does not change, inside [lo, hi]; gives up after max_expansions.
RootResult findRootFrom(const std::function<double(double)>& f, double x0, double dx, double lo, double hi,
                        const RootOptions& opt = {}, double grow = 2.0, int max_expansions = 60);

}  // namespace whirl

// A root of the flutter equation at one airspeed: its refinement (Newton on the bordered system, the p-k fixed
// point when Newton fails) and the comparisons the tracking uses. Private header of whirl_flutter.
#pragma once

#include "flutter_system.hpp"

#include "whirl/flutter/solver.hpp"
#include "whirl/flutter/types.hpp"

namespace whirl::flutter::detail {

struct Root {
    cdouble s;
    VecXc q;
    bool converged = false;
    int iterations = 0;
};

// q scaled to unit 2-norm with its largest component real and positive.
VecXc normalised(const VecXc& q);

// Newton iteration on the bordered system [T(s) T'(s) q; v^H 0] with omega = max(Im s, 0) updated at every step
// (both methods), from s0, q0; falls back to refineFixedPoint when it does not converge (refinement.cpp).
Root refine(const FlutterSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol);

// The classical p-k fixed point, when Newton fails (a multiple eigenvalue makes its bordered matrix singular):
// omega_k = max(Im s_k, 0), s_k+1 = the eigenvalue of the frozen problem T(s; omega_k) closest to s_k (in s
// and in shape, the tracking score), until s and omega agree to tol. Each step is a full linear eigenvalue
// problem, which a multiple root does not disturb. Returns `failed` (Newton's result) unless it converges.
Root refineFixedPoint(const FlutterSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol, const Root& failed);

// omega > tol |s| and omega > 0 (see SolverOptions::oscillatory_tol)
bool isOscillatory(cdouble s, double tol);
// The same root twice: s within 1e-6 relative and MAC > 0.99.
bool sameRoot(const Root& a, const Root& b);
// Tracking score between a branch's prediction and a candidate root: MAC, penalised by the distance in s.
double trackScore(cdouble sPred, const VecXc& qPrev, cdouble s, const VecXc& q);
// The root as a result point of the system's speed.
RootPoint toPoint(const FlutterTerms& sys, const Root& r, double osc_tol);

}  // namespace whirl::flutter::detail

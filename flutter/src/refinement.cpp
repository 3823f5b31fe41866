// Root refinement: Newton on the bordered flutter equation, the p-k fixed point, root comparisons (refinement.hpp).
#include "refinement.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace whirl::flutter::detail {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

VecXc normalised(const VecXc& q) {
    Eigen::Index imax = 0;
    q.cwiseAbs().maxCoeff(&imax);
    const double nrm = q.norm();
    if (!(nrm > 0.0)) return q;
    const cdouble ph = std::abs(q(imax)) > 0 ? q(imax) / std::abs(q(imax)) : cdouble(1.0);
    return q / (nrm * ph);
}

// Newton iteration on the bordered system [T(s) T'(s) q; v^H 0] with omega = max(Im s, 0) updated at
// every step (p-k and g-method alike). After the first step the LU of the bordered matrix is reused
// (chord step) when that step contracts by at least kChordRatio against the previous one; otherwise the
// chord step is discarded and a Newton step with a fresh LU is taken from the same point, so the
// iterates are never worse than plain Newton's. A root that converges in one Newton step costs one
// factorisation. Converges when the step and the omega mismatch are below tol.
Root refine(const FlutterSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol) {
    constexpr double kChordRatio = 0.25;
    const int n = sys.size();
    Root r;
    r.s = s0;
    r.q = normalised(q0);
    const VecXc v = r.q;  // v^H q = 1 fixes the eigenvector's scale and phase
    MatXc C1, C0, J(n + 1, n + 1);
    VecXc rhs(n + 1), d;
    Eigen::PartialPivLU<MatXc> lu;
    // with terms that are not affine in omega the frozen problem depends on omega = Im s, which is not analytic in
    // s: Newton then works on the real and imaginary parts (2n + 2 real unknowns) so that it converges
    // quadratically also for heavily damped roots (|sigma| >> omega), where the fixed point on omega alone creeps
    const bool real = sys.omegaDependent();
    MatXd JR = real ? MatXd(2 * n + 2, 2 * n + 2) : MatXd();
    Eigen::PartialPivLU<MatXd> luR;
    auto solve = [&](const VecXc& b) -> VecXc {
        if (!real) return lu.solve(b);
        VecXd br(2 * n + 2);
        br.head(n) = b.head(n).real();
        br.segment(n, n) = b.head(n).imag();
        br(2 * n) = b(n).real();
        br(2 * n + 1) = b(n).imag();
        const VecXd x = luR.solve(br);
        VecXc out(n + 1);
        out.head(n) = x.head(n).cast<cdouble>() + cdouble(0.0, 1.0) * x.segment(n, n).cast<cdouble>();
        out(n) = cdouble(x(2 * n), x(2 * n + 1));
        return out;
    };
    bool factored = false;
    double lastStep = 0.0;
    auto stepSize = [&](const VecXc& dd) {
        return std::abs(dd(n)) + dd.head(n).norm() * std::max(std::abs(r.s), 1e-3);
    };
    for (int it = 1; it <= maxit; ++it) {
        const double omega = std::max(r.s.imag(), 0.0);
        sys.quadratic(omega, C1, C0);
        // T = C0 + s^2 M + s C1 with real M and C1 split into real and imaginary parts (no complex-by-complex
        // element products)
        const cdouble s2 = r.s * r.s;
        const double a = r.s.real(), b = r.s.imag();
        MatXc T = C0;
        T.real() += s2.real() * sys.Mreal() + a * C1.real() - b * C1.imag();
        T.imag() += s2.imag() * sys.Mreal() + a * C1.imag() + b * C1.real();
        rhs.head(n).noalias() = -(T * r.q);
        rhs(n) = 1.0 - v.dot(r.q);
        if (it == 1) {
            // already a root (e.g. an exact eigenvalue of a problem affine in omega): accept it before any Newton
            // step, whose bordered matrix is singular at a multiple eigenvalue (identical propellers on uncoupled
            // structures give double roots)
            const double tscale = C0.norm() + std::norm(r.s) * sys.Mreal().norm() + std::abs(r.s) * C1.norm();
            if (rhs.head(n).norm() <= 1e-12 * tscale * r.q.norm() && std::abs(rhs(n)) < 1e-12) {
                r.converged = true;
                r.iterations = 0;
                break;
            }
        }
        bool chordOk = false;
        if (factored) {
            d = solve(rhs);
            chordOk = d.allFinite() && stepSize(d) < kChordRatio * lastStep;
        }
        if (!chordOk) {
            const VecXc dTq = (2.0 * r.s) * (sys.M() * r.q) + C1 * r.q;
            if (!real) {
                J.topLeftCorner(n, n) = T;
                J.topRightCorner(n, 1) = dTq;
                J.bottomLeftCorner(1, n) = v.adjoint();
                J(n, n) = 0.0;
                lu.compute(J);
            } else {
                // T depends on omega = Im s through the frozen terms: Newton in real unknowns (Re q, Im q, sigma,
                // omega), with dR/dsigma = T' q and dR/domega = i T' q + (dC0 + s dC1) q (0 where omega is clipped)
                VecXc dTw = cdouble(0.0, 1.0) * dTq;
                if (r.s.imag() > 0.0) {
                    MatXc dC1, dC0;
                    sys.omegaDerivative(omega, dC1, dC0);
                    dTw += dC0 * r.q + r.s * (dC1 * r.q);
                }
                JR.setZero();
                JR.block(0, 0, n, n) = T.real();
                JR.block(0, n, n, n) = -T.imag();
                JR.block(n, 0, n, n) = T.imag();
                JR.block(n, n, n, n) = T.real();
                JR.block(0, 2 * n, n, 1) = dTq.real();
                JR.block(n, 2 * n, n, 1) = dTq.imag();
                JR.block(0, 2 * n + 1, n, 1) = dTw.real();
                JR.block(n, 2 * n + 1, n, 1) = dTw.imag();
                JR.block(2 * n, 0, 1, n) = v.real().transpose();
                JR.block(2 * n, n, 1, n) = v.imag().transpose();
                JR.block(2 * n + 1, 0, 1, n) = -v.imag().transpose();
                JR.block(2 * n + 1, n, 1, n) = v.real().transpose();
                luR.compute(JR);
            }
            factored = true;
            d = solve(rhs);
        }
        if (!d.allFinite()) break;
        lastStep = stepSize(d);
        r.q += d.head(n);
        r.s += d(n);
        r.iterations = it;
        const double scale = std::max(std::abs(r.s), 1e-3);
        // a root with Im s < 0 is never consistent with the frozen omega = max(Im s, 0) >= 0 (it is the mirror of a
        // root with Im s > 0, or no root at all when omega is clipped to 0): it does not converge
        const double mismatch = std::abs(r.s.imag() - omega);
        if (std::abs(d(n)) < tol * scale && mismatch < std::max(tol * scale, 1e-12) &&
            d.head(n).norm() < 1e-6 * r.q.norm()) {
            r.converged = true;
            break;
        }
    }
    r.q = normalised(r.q);
    if (!r.converged) return refineFixedPoint(sys, s0, q0, maxit, tol, r);
    return r;
}

bool isOscillatory(cdouble s, double tol) { return s.imag() > tol * std::abs(s) && s.imag() > 0.0; }

Root refineFixedPoint(const FlutterSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol, const Root& failed) {
    Root r;
    r.s = s0;
    r.q = normalised(q0);
    VecXc s;
    MatXc q;
    // each step is a full eigenvalue solve: give up as soon as the steps stop contracting (three steps in a
    // row not smaller than 0.9 x the previous one), not only after maxit solves
    double lastDs = std::numeric_limits<double>::infinity();
    int stalled = 0;
    for (int it = 1; it <= maxit; ++it) {
        const double omega = std::max(r.s.imag(), 0.0);
        sys.allRoots(omega, s, q);
        int best = -1;
        double bs = -1e300;
        for (int k = 0; k < s.size(); ++k) {
            const double sc = trackScore(r.s, r.q, s(k), q.col(k));
            if (sc > bs) bs = sc, best = k;
        }
        if (best < 0 || !std::isfinite(s(best).real()) || !std::isfinite(s(best).imag())) break;
        const cdouble ds = s(best) - r.s;
        r.s = s(best);
        r.q = normalised(q.col(best));
        r.iterations = failed.iterations + it;
        const double scale = std::max(std::abs(r.s), 1e-3);
        if (std::abs(ds) < tol * scale && std::abs(std::max(r.s.imag(), 0.0) - omega) < std::max(tol * scale, 1e-12) &&
            r.s.imag() > -tol * scale) {
            r.converged = true;
            return r;
        }
        stalled = std::abs(ds) < 0.9 * lastDs ? 0 : stalled + 1;
        if (stalled >= 3) break;
        lastDs = std::abs(ds);
    }
    return failed;
}

RootPoint toPoint(const FlutterTerms& sys, const Root& r, double osc_tol) {
    RootPoint p;
    p.V = sys.V();
    p.sigma = r.s.real();
    p.oscillatory = isOscillatory(r.s, osc_tol);
    p.omega = p.oscillatory ? r.s.imag() : 0.0;
    p.f_hz = p.omega / (2.0 * kPi);
    p.g = p.oscillatory ? 2.0 * p.sigma / p.omega : kNaN;
    p.k = sys.reducedFrequency(std::max(p.omega, 0.0));
    p.shape = r.q;
    p.converged = r.converged;
    p.extrapolated = sys.extrapolated(std::max(r.s.imag(), 0.0));
    p.iterations = r.iterations;
    return p;
}

bool sameRoot(const Root& a, const Root& b) {
    const double scale = std::max({std::abs(a.s), std::abs(b.s), 1e-3});
    return std::abs(a.s - b.s) < 1e-6 * scale && mac(a.q, b.q) > 0.99;
}

double trackScore(cdouble sPred, const VecXc& qPrev, cdouble s, const VecXc& q) {
    const double scale = std::max(std::abs(sPred), 1e-3);
    return mac(qPrev, q) - std::min(1.0, std::abs(s - sPred) / scale);
}

}  // namespace whirl::flutter::detail

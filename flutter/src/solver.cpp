// g-method and p-k flutter solvers with MAC tracking (see solver.hpp for the formulation).
#include "whirl/flutter/solver.hpp"

#include "whirl/error.hpp"
#include "whirl/parallel.hpp"
#include "whirl/roots.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <limits>
#include <tuple>

namespace whirl::flutter {

const char* toString(Method m) { return m == Method::GMethod ? "g-method" : "p-k"; }

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Phi^T H Phi for a real Phi (6 x n) and a complex 6x6 H, as two real products (half the work of a
// complex product), added to `out` times `scale`.
void addProjection(const MatXd& phiT, const MatXd& phi, const Mat6c& H, cdouble scale, MatXc& out) {
    const MatXd HPr = H.real() * phi, HPi = H.imag() * phi;
    const MatXd Pr = phiT * HPr, Pi = phiT * HPi;
    out.real() += scale.real() * Pr - scale.imag() * Pi;
    out.imag() += scale.real() * Pi + scale.imag() * Pr;
}

// The flutter equation of one model at one airspeed: A(omega), dA/domega and the frozen-omega
// quadratic eigenproblem M s^2 + C1 s + C0 shared by both methods. Propeller models that are affine in
// omega (H = H0 + i omega H1, e.g. Houbolt-Reed) are projected onto the modes once, here; the others at
// every evaluation. All const members are thread-safe when the propeller and aero models are.
class SpeedSystem {
public:
    SpeedSystem(const ModalModel& m, double V, Method method) : m_(m), V_(V), method_(method), n_(m.size()) {
        Mc_ = m.M.cast<cdouble>();
        Mr_ = m.M;
        Kc_ = m.K.cast<cdouble>();
        Dc_ = m.D.size() ? MatXc(m.D.cast<cdouble>()) : MatXc::Zero(n_, n_);
        hyst_ = VecXd::Zero(n_);
        if (m.g.size())
            for (int j = 0; j < n_; ++j) hyst_(j) = m.g(j) * m.K(j, j);
        if (m.aero) qinf_ = 0.5 * m.aero->rho * V * V;
        A0_ = MatXc::Zero(n_, n_);
        A1_ = MatXc::Zero(n_, n_);
        Mat6c H0, H1;
        for (std::size_t p = 0; p < m.propellers.size(); ++p) {
            const MatXd phi = m.propellers[p].phi, phiT = phi.transpose();
            // each propeller term split into its exactly affine part (gyroscopic, steady-load, quasi-steady
            // Houbolt-Reed terms) and its general rest (an identified TM): a sum of both keeps the affine terms exact
            const bool general = m.propellers[p].model->split(V, H0, H1);
            addProjection(phiT, phi, H0, 1.0, A0_);
            addProjection(phiT, phi, H1, 1.0, A1_);
            if (general) {
                general_.push_back(p);
                phi_.push_back(phi);
                phiT_.push_back(phiT);
            }
        }
        iA1_ = cdouble(0.0, 1.0) * A1_;
    }
    int size() const { return n_; }
    double V() const { return V_; }
    const MatXc& M() const { return Mc_; }
    const MatXd& Mreal() const { return Mr_; }

    // A(omega) for omega >= 0 (the non-affine propeller terms and the airframe aerodynamics).
    MatXc Ageneral(double omega) const {
        MatXc out = MatXc::Zero(n_, n_);
        for (std::size_t i = 0; i < general_.size(); ++i)
            addProjection(phiT_[i], phi_[i], m_.propellers[general_[i]].model->generalH(V_, omega), 1.0, out);
        if (m_.aero && qinf_ > 0.0) out += qinf_ * m_.aero->Q(omega * m_.aero->ref_length / V_);
        if (omega > 0.0)
            for (int j = 0; j < n_; ++j) out(j, j) -= cdouble(0.0, hyst_(j));
        return out;
    }
    MatXc A(double omega) const {
        MatXc out = Ageneral(omega);
        out += A0_;
        out += omega * iA1_;
        return out;
    }
    // dA/domega of the non-affine part (the hysteretic term is constant for omega > 0).
    MatXc dAgeneral(double omega) const {
        MatXc out = MatXc::Zero(n_, n_);
        for (std::size_t i = 0; i < general_.size(); ++i)
            addProjection(phiT_[i], phi_[i], m_.propellers[general_[i]].model->generalDHdomega(V_, omega), 1.0, out);
        if (m_.aero && qinf_ > 0.0) {
            const double b = m_.aero->ref_length, k = omega * b / V_;
            MatXc dQ;
            if (m_.aero->dQdk) {
                dQ = m_.aero->dQdk(k);
            } else {
                const double h = 1e-5 * std::max(k, 1e-2);
                dQ = k >= h ? MatXc((m_.aero->Q(k + h) - m_.aero->Q(k - h)) / (2.0 * h))
                            : MatXc((m_.aero->Q(k + h) - m_.aero->Q(k)) / h);
            }
            out += (qinf_ * b / V_) * dQ;
        }
        return out;
    }
    // Frozen-omega quadratic problem: p-k: C1 = D, C0 = K - A; g: C1 = D - A', C0 = K - A + i omega A',
    // A' = dA/ds = -i dA/domega, i.e. C1 = D + i dA/domega, C0 = K - A + omega dA/domega. For the affine
    // part (A = A0 + i omega A1) the g-method terms are exactly C1 = D - A1, C0 = K - A0.
    // Whether the frozen problem depends on omega at all (terms that are not affine in omega)
    bool omegaDependent() const {
        return !general_.empty() || (m_.aero && qinf_ > 0.0) || (hyst_.size() && hyst_.cwiseAbs().maxCoeff() > 0.0);
    }
    // d/domega of C1 and C0 of the frozen problem (for Newton on omega = Im s): p-k dC0 = -dA/domega, dC1 = 0;
    // g-method dC1 = i d2A, dC0 = omega d2A with d2A = d^2 A / domega^2 (central difference of dA/domega). The
    // hysteretic term is constant for omega > 0.
    void omegaDerivative(double omega, MatXc& dC1, MatXc& dC0) const {
        if (method_ == Method::PK) {
            dC0 = -dAgeneral(omega);
            dC1 = MatXc::Zero(n_, n_);
            return;
        }
        const double h = 1e-4 * std::max(omega, 1.0);
        const MatXc d2 = omega >= h ? MatXc((dAgeneral(omega + h) - dAgeneral(omega - h)) / (2.0 * h))
                                    : MatXc((dAgeneral(omega + h) - dAgeneral(omega)) / h);
        dC1 = cdouble(0.0, 1.0) * d2;
        dC0 = omega * d2;
    }
    void quadratic(double omega, MatXc& C1, MatXc& C0) const {
        const bool general = omegaDependent();
        if (method_ == Method::GMethod) {
            C1 = Dc_ - A1_;
            C0 = Kc_ - A0_;
            if (general) {
                const MatXc dA = dAgeneral(omega);
                C1 += cdouble(0.0, 1.0) * dA;
                C0 -= Ageneral(omega);
                C0 += omega * dA;
            }
        } else {
            // p-k: the terms affine in s (viscous damping, gyroscopic matrices, quasi-steady Houbolt-Reed) enter
            // exactly, A0 + s A1, as NASTRAN's PK method treats its viscous damping matrix B; only the tabulated
            // terms (identified TMs, airframe Q(k)) are frozen at omega = Im s (Hassig 1971). Freezing i omega A1
            // as well would make the iteration diverge for strong gyroscopic coupling (J Omega > 2 M omega).
            C1 = Dc_ - A1_;
            C0 = Kc_ - A0_;
            if (general) C0 -= Ageneral(omega);
        }
    }
    // All 2n eigenpairs of the frozen-omega problem (companion linearisation).
    void allRoots(double omega, VecXc& s, MatXc& q) const {
        MatXc C1, C0;
        quadratic(omega, C1, C0);
        Eigen::PartialPivLU<MatXc> lu(Mc_);
        MatXc L = MatXc::Zero(2 * n_, 2 * n_);
        L.topRightCorner(n_, n_).setIdentity();
        L.bottomLeftCorner(n_, n_) = -lu.solve(C0);
        L.bottomRightCorner(n_, n_) = -lu.solve(C1);
        Eigen::ComplexEigenSolver<MatXc> es(L);
        if (es.info() != Eigen::Success) throw Error(fmt::format("flutter: eigenvalue solver failed at V = {} m/s", V_));
        s = es.eigenvalues();
        q = es.eigenvectors().topRows(n_);
    }
    // Whether a propeller term is evaluated outside its data at omega (an allowed extrapolation of a TM beyond
    // its speed or frequency table).
    bool extrapolated(double omega) const {
        for (const auto& p : m_.propellers)
            if (p.model->extrapolated(V_, omega)) return true;
        return false;
    }
    // Real part of the static (s = 0) matrix of the flutter equation, T(0) = K - A(V, 0), the same for both
    // methods (at s = 0 the g-method's expansion and p-k's freezing coincide; the hysteretic term is 0 at
    // omega = 0). A general term whose data start above omega = 0 (a TM or Q(k) table without its 0 entry) is
    // taken at its lowest tabulated frequency, and `held` is set.
    MatXd staticStiffness(bool& held) const {
        MatXd out = m_.K - A0_.real();
        for (std::size_t i = 0; i < general_.size(); ++i) {
            const PropellerModel& pm = *m_.propellers[general_[i]].model;
            const double w = pm.lowestOmega();
            held = held || w > 0.0 || pm.extrapolated(V_, w);
            MatXc g = MatXc::Zero(n_, n_);
            addProjection(phiT_[i], phi_[i], pm.generalH(V_, w), 1.0, g);
            out -= g.real();
        }
        if (m_.aero && qinf_ > 0.0) {
            held = held || m_.aero->k_min > 0.0;
            out -= qinf_ * m_.aero->Q(m_.aero->k_min).real();
        }
        return out;
    }
    double reducedFrequency(double omega) const {
        return (m_.aero && V_ > 0.0) ? omega * m_.aero->ref_length / V_ : kNaN;
    }

private:
    const ModalModel& m_;
    double V_;
    Method method_;
    int n_;
    MatXc Mc_, Kc_, Dc_;
    MatXd Mr_;
    VecXd hyst_;
    double qinf_ = 0.0;
    MatXc A0_, A1_, iA1_;              // projected affine propeller terms (iA1_ = i A1)
    std::vector<std::size_t> general_;  // indices of the non-affine propellers
    std::vector<MatXd> phi_, phiT_;     // their hub mode shapes
};

struct Root {
    cdouble s;
    VecXc q;
    bool converged = false;
    int iterations = 0;
};

VecXc normalised(const VecXc& q) {
    Eigen::Index imax = 0;
    q.cwiseAbs().maxCoeff(&imax);
    const double nrm = q.norm();
    if (!(nrm > 0.0)) return q;
    const cdouble ph = std::abs(q(imax)) > 0 ? q(imax) / std::abs(q(imax)) : cdouble(1.0);
    return q / (nrm * ph);
}

Root refine(const SpeedSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol);

// The classical p-k fixed point, when Newton fails (a multiple eigenvalue makes its bordered matrix singular):
// omega_k = max(Im s_k, 0), s_k+1 = the eigenvalue of the frozen problem T(s; omega_k) closest to s_k (in s
// and in shape, the tracking score), until s and omega agree to tol. Each step is a full linear eigenvalue
// problem, which a multiple root does not disturb. Returns `failed` (Newton's result) unless it converges.
Root refineFixedPoint(const SpeedSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol, const Root& failed);

// Newton iteration on the bordered system [T(s) T'(s) q; v^H 0] with omega = max(Im s, 0) updated at
// every step (p-k and g-method alike). After the first step the LU of the bordered matrix is reused
// (chord step) when that step contracts by at least kChordRatio against the previous one; otherwise the
// chord step is discarded and a Newton step with a fresh LU is taken from the same point, so the
// iterates are never worse than plain Newton's. A root that converges in one Newton step costs one
// factorisation. Converges when the step and the omega mismatch are below tol.
Root refine(const SpeedSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol) {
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

double trackScore(cdouble sPred, const VecXc& qPrev, cdouble s, const VecXc& q);

Root refineFixedPoint(const SpeedSystem& sys, cdouble s0, const VecXc& q0, int maxit, double tol, const Root& failed) {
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

RootPoint toPoint(const SpeedSystem& sys, const Root& r, double osc_tol) {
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

// Tracking score between a branch's prediction and a candidate root: MAC, penalised by the distance in s.
double trackScore(cdouble sPred, const VecXc& qPrev, cdouble s, const VecXc& q) {
    const double scale = std::max(std::abs(sPred), 1e-3);
    return mac(qPrev, q) - std::min(1.0, std::abs(s - sPred) / scale);
}

// The real eigenvalues of the static stiffness T(0) at one speed: the sign of det T(0) as the product of the signs
// of those outside the zero band (complex pairs have a positive product), the number of negative ones, the real
// eigenvalue of smallest |lambda| (signed: its sign change is the direction of a divergence crossing) and its
// null vector. Divergence is a static phenomenon: the mass matrix takes no part.
struct StaticInertia {
    int sign = 1;
    int n_neg = 0;
    double min_abs = std::numeric_limits<double>::infinity();
    double nearest = 0.0;  // the real eigenvalue of smallest |lambda|
    VecXc null;
    bool held = false;
};

class StaticStiffness {
public:
    explicit StaticStiffness(const ModalModel& m) : m_(m) {
        // eigenvalues within 1e-9 of the structure's largest stiffness eigenvalue are zero (rigid-body modes
        // without aerodynamic stiffness): they count for neither sign
        const Eigen::SelfAdjointEigenSolver<MatXd> es(0.5 * (m.K + m.K.transpose()), Eigen::EigenvaluesOnly);
        band_ = 1e-9 * (es.eigenvalues().size() ? es.eigenvalues().cwiseAbs().maxCoeff() : 0.0);
    }
    StaticInertia at(double V) const {
        StaticInertia r;
        const SpeedSystem sys(m_, V, Method::GMethod);
        const MatXd S = sys.staticStiffness(r.held);
        if (!S.allFinite()) throw Error(fmt::format("flutter: the static stiffness at V = {:.6g} m/s is not finite", V));
        const Eigen::EigenSolver<MatXd> es(S, true);
        if (es.info() != Eigen::Success) throw Error(fmt::format("flutter: eigenvalue solver failed on the static stiffness at V = {} m/s", V));
        for (Eigen::Index i = 0; i < S.rows(); ++i) {
            const cdouble lam = es.eigenvalues()(i);
            if (lam.imag() != 0.0) continue;  // a complex pair (EigenSolver returns real eigenvalues with Im exactly 0)
            const double a = std::abs(lam.real());
            if (a < r.min_abs) {
                r.min_abs = a;
                r.nearest = lam.real();
                r.null = es.eigenvectors().col(i);
            }
            if (a <= band_) continue;
            if (lam.real() < 0.0) {
                r.sign = -r.sign;
                ++r.n_neg;
            }
        }
        if (!std::isfinite(r.min_abs)) r.min_abs = 0.0;  // no real eigenvalue at all (n even, all complex)
        return r;
    }

private:
    const ModalModel& m_;
    double band_ = 0.0;
};

class Tracker {
public:
    Tracker(const ModalModel& m, const SolverOptions& o, FlutterResult& res) : m_(m), o_(o), res_(res) {}

    // Roots of all branches at speed V, continuing from `prev` (predictions sPred).
    std::vector<Root> step(double V, const std::vector<Root>& prev, const std::vector<cdouble>& sPred) {
        const SpeedSystem sys(m_, V, o_.method);
        const std::size_t n = prev.size();
        std::vector<Root> out(n);
        parallelFor(n, o_.threads, [&](std::size_t j) {
            out[j] = refine(sys, sPred[j], prev[j].q, o_.max_iterations, o_.tolerance);
        }, 12);
        // roots lost (not converged) or taken twice: search among all roots of the frozen problem
        std::vector<char> bad(n, 0);
        for (std::size_t j = 0; j < n; ++j) {
            if (!out[j].converged) bad[j] = 1;
            for (std::size_t i = 0; i < j; ++i)
                if (sameRoot(out[i], out[j])) {
                    // keep the root for the branch whose prediction it matches best
                    const double si = trackScore(sPred[i], prev[i].q, out[i].s, out[i].q);
                    const double sj = trackScore(sPred[j], prev[j].q, out[j].s, out[j].q);
                    bad[si >= sj ? j : i] = 1;
                }
        }
        for (std::size_t j = 0; j < n; ++j)
            if (bad[j]) rescue(sys, j, prev, sPred, out, bad);
        // one-to-one assignment of the roots to the branches by MAC (Hungarian)
        MatXd score(n, n);
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t k = 0; k < n; ++k) score(j, k) = trackScore(sPred[j], prev[j].q, out[k].s, out[k].q);
        const std::vector<int> col = assignMax(score);
        std::vector<Root> assigned(n);
        for (std::size_t j = 0; j < n; ++j) assigned[j] = out[col[j]];
        takeUnstableRealRoots(sys, assigned);
        for (std::size_t j = 0; j < n; ++j) {
            const Root& r = assigned[j];
            const double k = sys.reducedFrequency(std::max(r.s.imag(), 0.0));
            // k only where the model has a reference length (airframe aerodynamics)
            const std::string ktext = std::isfinite(k) ? fmt::format(", k = {:.4g}", k) : std::string();
            if (!r.converged)
                warn(fmt::format("flutter ({}): mode {} at V = {:.6g} m/s{} (f = {:.4g} Hz): iteration did not "
                                 "converge in {} iterations",
                                 toString(o_.method), j + 1, V, ktext, r.s.imag() / (2 * kPi), r.iterations));
            const double link = mac(prev[j].q, r.q);
            if (link < o_.min_mac_warning)
                warn(fmt::format("flutter ({}): mode {} at V = {:.6g} m/s{}: weak tracking link (MAC {:.3f} to "
                                 "the previous speed); refine the speed steps",
                                 toString(o_.method), j + 1, V, ktext, link));
        }
        return assigned;
    }

    // Single branch at speed V from a given state (used by the crossing refinement).
    Root single(double V, const Root& from, cdouble sPred) const {
        const SpeedSystem sys(m_, V, o_.method);
        return refine(sys, sPred, from.q, o_.max_iterations, o_.tolerance);
    }

    // Initial roots at the first speed. The start-up problem treats the terms that are affine in omega
    // (gyroscopic matrices, quasi-steady Houbolt-Reed) exactly, as A0 + s A1, whatever the method, and freezes
    // only the general terms (tabulated TMs, airframe Q(k)) at the mean structural frequency: so a strongly
    // gyroscopic rotor (J Omega omega > K) starts from its true in-vacuo whirl modes instead of the
    // non-oscillatory roots that freezing i omega G at a mean frequency would give. Of the 2n roots the n with
    // the largest frequency are taken (non-oscillatory ones by largest real part, so a divergent root is kept
    // rather than its stable partner), assigned to the structural modes by MAC, then refined by the method.
    std::vector<Root> start(double V) {
        const SpeedSystem sys(m_, V, o_.method), exact(m_, V, Method::GMethod);
        VecXd w;
        MatXd phi;
        structuralModes(m_, w, phi);
        const int n = m_.size();
        VecXc s;
        MatXc q;
        exact.allRoots(w.mean(), s, q);
        std::vector<int> idx(2 * n);
        for (int i = 0; i < 2 * n; ++i) idx[i] = i;
        auto rank = [&](int i) {  // oscillatory first (by frequency), then non-oscillatory by real part
            const bool osc = isOscillatory(s(i), o_.oscillatory_tol);
            const bool neg = s(i).imag() < -o_.oscillatory_tol * std::abs(s(i));
            return std::make_tuple(osc ? 2 : (neg ? 0 : 1), osc ? s(i).imag() : s(i).real());
        };
        std::sort(idx.begin(), idx.end(), [&](int a, int b) { return rank(a) > rank(b); });
        MatXd score(n, n);
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                score(j, k) = trackScore(cdouble(0.0, w(j)), phi.col(j).cast<cdouble>(), s(idx[k]), q.col(idx[k]));
        const std::vector<int> col = assignMax(score);
        std::vector<Root> prev(n);
        std::vector<cdouble> pred(n);
        for (int j = 0; j < n; ++j) {
            prev[j].s = s(idx[col[j]]);
            prev[j].q = q.col(idx[col[j]]);
            pred[j] = prev[j].s;
        }
        return step(V, prev, pred);
    }

    void warnMessage(std::string msg) { warn(std::move(msg)); }
    void warn(std::string msg) {
        spdlog::warn("{}", msg);
        ++res_.warnings;
        res_.warning_messages.push_back(std::move(msg));
    }

private:
    // A mode that has become non-oscillatory has two real roots; the tracker must hold the unstable one.
    // The real roots of either method are the real eigenvalues of the frozen problem at omega = 0: any such
    // root with sigma above the neutral band that no branch holds replaces the stable real root of the branch
    // whose shape it matches best (MAC >= 0.5). (The divergence points themselves come from the static
    // stiffness, findDivergencePoints, which does not depend on the tracking.)
    void takeUnstableRealRoots(const SpeedSystem& sys, std::vector<Root>& roots) const {
        const std::size_t n = roots.size();
        std::vector<std::size_t> real;
        for (std::size_t j = 0; j < n; ++j)
            if (!isOscillatory(roots[j].s, o_.oscillatory_tol)) real.push_back(j);
        if (real.empty()) return;
        VecXc s;
        MatXc q;
        sys.allRoots(0.0, s, q);
        const double sig_tol = 0.5 * o_.neutral_g * res_.omega_ref;
        for (int k = 0; k < s.size(); ++k) {
            if (!(s(k).real() > sig_tol) || std::abs(s(k).imag()) > o_.oscillatory_tol * std::abs(s(k))) continue;
            Root cand = refine(sys, cdouble(s(k).real(), 0.0), q.col(k), o_.max_iterations, o_.tolerance);
            if (!cand.converged || isOscillatory(cand.s, o_.oscillatory_tol)) continue;
            bool held = false;
            for (const auto& r : roots) held = held || sameRoot(r, cand);
            if (held) continue;
            std::size_t best = n;
            double bestMac = 0.5;
            for (std::size_t j : real) {
                if (roots[j].s.real() >= cand.s.real()) continue;
                const double m = mac(roots[j].q, cand.q);
                if (m >= bestMac) {
                    bestMac = m;
                    best = j;
                }
            }
            if (best < n) roots[best] = cand;
        }
    }

    void rescue(const SpeedSystem& sys, std::size_t j, const std::vector<Root>& prev, const std::vector<cdouble>& sPred,
                std::vector<Root>& out, std::vector<char>& bad) {
        VecXc s;
        MatXc q;
        sys.allRoots(std::max(sPred[j].imag(), 0.0), s, q);
        std::vector<std::pair<double, int>> cand;
        for (int k = 0; k < s.size(); ++k) cand.emplace_back(-trackScore(sPred[j], prev[j].q, s(k), q.col(k)), k);
        std::sort(cand.begin(), cand.end());
        for (const auto& c : cand) {
            Root r = refine(sys, s(c.second), q.col(c.second), o_.max_iterations, o_.tolerance);
            if (!r.converged) continue;
            bool taken = false;
            for (std::size_t i = 0; i < out.size(); ++i)
                if (i != j && !bad[i] && sameRoot(out[i], r)) taken = true;
            if (taken) continue;
            out[j] = r;
            bad[j] = 0;
            return;
        }
        // nothing better: keep the Newton result (flagged as not converged if it was)
    }

    const ModalModel& m_;
    const SolverOptions& o_;
    FlutterResult& res_;
};

cdouble predict(const ModeBranch& b, const std::vector<Root>& last, std::size_t j, double Vnext,
                const std::vector<double>& speeds, std::size_t i) {
    // linear extrapolation in V of s from the last two speeds
    if (i < 1) return last[j].s;
    const RootPoint& p1 = b.points[i];
    const RootPoint& p0 = b.points[i - 1];
    const double t = (Vnext - speeds[i]) / (speeds[i] - speeds[i - 1]);
    const cdouble s1(p1.sigma, p1.omega), s0(p0.sigma, p0.omega);
    return s1 + t * (s1 - s0);
}

}  // namespace

namespace {
// +1 unstable, 0 neutral or stable (see SolverOptions::neutral_g); the value whose zero is the crossing
int unstable(const RootPoint& p, const SolverOptions& opt, double omega_ref) {
    if (p.oscillatory) return p.g > opt.neutral_g ? 1 : 0;
    return p.sigma > 0.5 * opt.neutral_g * omega_ref ? 1 : 0;
}
}  // namespace

ConvergenceVerdict assessConvergence(const FlutterResult& r) {
    ConvergenceVerdict v;
    const FlutterPoint* crit = nullptr;
    for (const auto& f : r.flutter_points)
        if (f.onset && (!crit || f.V < crit->V)) crit = &f;
    if (crit) v.v_critical = crit->V;
    const double vc = crit ? crit->V : std::numeric_limits<double>::infinity();
    if (crit && !crit->converged)
        v.issues.push_back(fmt::format("the lowest onset (mode {}, V = {:.6g} m/s) was not located: interpolated between speeds",
                                       crit->mode + 1, crit->V));
    if (crit && crit->extrapolated)
        v.issues.push_back(fmt::format("the lowest onset (mode {}, V = {:.6g} m/s, f = {:.4g} Hz) rests on a TM extrapolated beyond "
                                       "its speed or frequency table",
                                       crit->mode + 1, crit->V, crit->f_hz));
    for (const auto& f : r.flutter_points) {
        if (&f == crit || f.converged) continue;
        if (f.V <= vc) v.issues.push_back(fmt::format("flutter point of mode {} near V = {:.6g} m/s not located", f.mode + 1, f.V));
        else ++v.beyond_critical;
    }
    for (const auto& b : r.modes)
        for (const auto& p : b.points) {
            if (p.converged) continue;
            if (p.V <= vc) v.issues.push_back(fmt::format("mode {} at V = {:.6g} m/s: root not converged", b.index + 1, p.V));
            else ++v.beyond_critical;
        }
    v.critical_ok = v.issues.empty();
    return v;
}

bool FlutterResult::converged() const {
    for (const auto& b : modes)
        for (const auto& p : b.points)
            if (!p.converged) return false;
    for (const auto& f : flutter_points)
        if (!f.converged) return false;
    return true;
}

std::vector<FlutterPoint> findFlutterPoints(const FlutterResult& r, const SolverOptions& opt) {
    std::vector<FlutterPoint> pts;
    for (const auto& b : r.modes) {
        if (b.points.empty()) continue;
        const RootPoint& p0 = b.points.front();
        if (unstable(p0, opt, r.omega_ref)) {
            FlutterPoint fp;
            fp.mode = b.index;
            fp.V = p0.V;
            fp.omega = p0.omega;
            fp.f_hz = p0.f_hz;
            fp.onset = true;
            fp.below_range = true;
            fp.divergence = !p0.oscillatory;
            fp.converged = p0.converged;
            fp.shape = p0.shape;
            pts.push_back(fp);
        }
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const RootPoint &a = b.points[i], &c = b.points[i + 1];
            const int ua = unstable(a, opt, r.omega_ref), uc = unstable(c, opt, r.omega_ref);
            if (ua == uc) continue;
            const bool useG = a.oscillatory && c.oscillatory;
            const double ya = useG ? a.g : a.sigma, yc = useG ? c.g : c.sigma;
            const double t = yc != ya ? std::clamp(-ya / (yc - ya), 0.0, 1.0) : 0.5;
            FlutterPoint fp;
            fp.mode = b.index;
            fp.V = a.V + t * (c.V - a.V);
            fp.omega = a.omega + t * (c.omega - a.omega);
            fp.f_hz = fp.omega / (2.0 * kPi);
            fp.onset = uc == 1;
            // a crossing next to a non-oscillatory root is a divergence when the unstable side is non-oscillatory
            fp.divergence = uc == 1 ? !c.oscillatory : !a.oscillatory;
            if (fp.divergence) fp.omega = fp.f_hz = 0.0;
            fp.converged = false;  // interpolated; solveFlutter sets it after refinement
            fp.interval = static_cast<int>(i);
            fp.shape = uc == 1 ? c.shape : a.shape;
            pts.push_back(fp);
        }
    }
    std::sort(pts.begin(), pts.end(), [](const FlutterPoint& x, const FlutterPoint& y) { return x.V < y.V; });
    return pts;
}

namespace {
// The branch of a divergence whose unstable side is speed index iu and stable side is (the other bracketing
// speed): the branch holding a non-oscillatory unstable root at iu (several: the best MAC with the null vector v),
// else the branch whose root passes nearest to s = 0 at the bracketing speeds (the root that goes through zero; the
// tracker may hold its stable real partner). MAC alone would compare modal coordinates of different units.
int divergenceBranch(const FlutterResult& r, std::size_t iu, std::size_t is, const VecXc& v) {
    int best = -1;
    double bm = -1.0;
    for (const auto& b : r.modes) {
        const RootPoint& p = b.points[iu];
        if (p.oscillatory || !(p.sigma > 0.0)) continue;
        const double m = mac(p.shape, v);
        if (m > bm) bm = m, best = b.index;
    }
    if (best >= 0) return best;
    double dmin = std::numeric_limits<double>::infinity();
    for (const auto& b : r.modes) {
        const double d = std::min(std::abs(cdouble(b.points[iu].sigma, b.points[iu].omega)),
                                  std::abs(cdouble(b.points[is].sigma, b.points[is].omega)));
        if (d < dmin) dmin = d, best = b.index;
    }
    return std::max(best, 0);
}
}  // namespace

namespace {
std::vector<FlutterPoint> divergencePoints(const StaticStiffness& st, const std::vector<StaticInertia>& in, const FlutterResult& r,
                                           const SolverOptions& opt) {
    std::vector<FlutterPoint> pts;
    const std::vector<double>& V = r.speeds;
    if (V.empty() || r.modes.empty()) return pts;
    if (in.front().n_neg > 0) {
        FlutterPoint fp;
        fp.V = V.front();
        fp.onset = true;
        fp.below_range = true;
        fp.divergence = true;
        fp.extrapolated = in.front().held;
        fp.mode = divergenceBranch(r, 0, 0, in.front().null);
        fp.shape = normalised(in.front().null);
        pts.push_back(fp);
    }
    for (std::size_t i = 0; i + 1 < V.size(); ++i) {
        if (in[i].sign == in[i + 1].sign) continue;
        const double Va = V[i], Vb = V[i + 1];
        auto fun = [&](double v) {
            const StaticInertia s = st.at(v);
            return s.sign * s.min_abs;
        };
        RootOptions ro;
        ro.x_tol_rel = opt.crossing_tolerance;
        ro.max_iterations = 100;
        const RootResult rr = findRoot(fun, Va, Vb, in[i].sign * in[i].min_abs, in[i + 1].sign * in[i + 1].min_abs, ro);
        FlutterPoint fp;
        fp.divergence = true;
        // onset: the eigenvalue through zero goes from positive to negative (a stiffness lost); when the nearest
        // eigenvalues of the two ends are not one crossing pair, the count of negative ones decides
        fp.onset = in[i].nearest > 0.0 && in[i + 1].nearest < 0.0   ? true
                   : in[i].nearest < 0.0 && in[i + 1].nearest > 0.0 ? false
                                                                      : in[i + 1].n_neg > in[i].n_neg;
        fp.interval = static_cast<int>(i);
        fp.converged = rr.converged;
        fp.V = rr.converged ? rr.x : 0.5 * (Va + Vb);
        const StaticInertia at = st.at(fp.V);
        fp.extrapolated = at.held;
        fp.shape = normalised(at.null);
        fp.mode = fp.onset ? divergenceBranch(r, i + 1, i, at.null) : divergenceBranch(r, i, i + 1, at.null);
        pts.push_back(fp);
    }
    return pts;
}
}  // namespace

std::vector<FlutterPoint> findDivergencePoints(const ModalModel& model, const FlutterResult& r, const SolverOptions& opt) {
    const StaticStiffness st(model);
    std::vector<StaticInertia> in;
    in.reserve(r.speeds.size());
    for (double v : r.speeds) in.push_back(st.at(v));
    return divergencePoints(st, in, r, opt);
}

namespace {
// The static divergence points of the static stiffness replace the tracked branches' divergence crossings
// (the tracker sees a divergence only when it holds the real unstable root; the static stiffness never misses
// one). A branch unstable at the first speed keeps its tracked below_range point.
template <class Warn>
void mergeDivergence(const StaticStiffness& st, const std::vector<StaticInertia>& in, FlutterResult& res, const SolverOptions& opt,
                     Warn&& warn) {
    std::vector<FlutterPoint> kept;
    bool belowDivergence = false;
    for (const auto& fp : res.flutter_points) {
        if (fp.divergence && !fp.below_range) continue;
        belowDivergence = belowDivergence || (fp.divergence && fp.below_range);
        kept.push_back(fp);
    }
    for (const auto& fp : divergencePoints(st, in, res, opt)) {
        if (fp.below_range) {
            if (belowDivergence) continue;
            warn(fmt::format("flutter ({}): the static stiffness K - A(V, 0) has a negative eigenvalue already at the first "
                             "speed V = {:.6g} m/s (divergence at or below it, mode {}); lower the start of the speed range",
                             toString(opt.method), fp.V, fp.mode + 1));
        } else if (!fp.converged) {
            warn(fmt::format("flutter ({}): divergence near V = {:.6g} m/s (mode {}): the static stiffness's sign change was "
                             "not located, using the middle of the bracketing speeds",
                             toString(opt.method), fp.V, fp.mode + 1));
        }
        kept.push_back(fp);
    }
    res.flutter_points = std::move(kept);
}
}  // namespace

FlutterResult solveFlutter(const ModalModel& model, const std::vector<double>& speeds, const SolverOptions& opt) {
    model.validate();
    if (speeds.empty()) throw Error("flutter: the speed list is empty");
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        if (!std::isfinite(speeds[i]) || speeds[i] < 0.0)
            throw Error(fmt::format("flutter: speed {} must be finite and >= 0 (got {})", i, speeds[i]));
        if (i > 0 && !(speeds[i] > speeds[i - 1]))
            throw Error(fmt::format("flutter: speeds must increase strictly (V[{}] = {} after {})", i, speeds[i],
                                    speeds[i - 1]));
    }
    if (model.aero && !(speeds.front() > 0.0))
        throw Error("flutter: airframe aerodynamics need V > 0 (reduced frequency omega b / V); start the speeds above 0");
    if (opt.max_iterations < 1) throw Error("flutter: max_iterations must be >= 1");
    if (!(opt.tolerance > 0.0)) throw Error("flutter: tolerance must be > 0");

    FlutterResult res;
    res.method = opt.method;
    res.speeds = speeds;
    {
        VecXd w;
        MatXd phi;
        structuralModes(model, w, phi);
        const double wmax = w.size() ? w.cwiseAbs().maxCoeff() : 0.0;
        res.omega_ref = 1.0;
        for (int i = 0; i < w.size(); ++i)
            if (w(i) > 1e-6 * wmax) {
                res.omega_ref = w(i);
                break;
            }
    }
    Tracker tr(model, opt, res);
    const int n = model.size();
    res.modes.resize(n);
    for (int j = 0; j < n; ++j) res.modes[j].index = j;

    // the static stiffness at every speed (divergence points)
    const StaticStiffness statics(model);
    std::vector<StaticInertia> inertia;
    inertia.reserve(speeds.size());
    for (double v : speeds) inertia.push_back(statics.at(v));
    std::vector<Root> cur = tr.start(speeds.front());
    std::vector<std::vector<Root>> states;  // per speed, for the crossing refinement
    states.reserve(speeds.size());
    auto record = [&](double V, const std::vector<Root>& roots) {
        const SpeedSystem sys(model, V, opt.method);
        for (int j = 0; j < n; ++j) res.modes[j].points.push_back(toPoint(sys, roots[j], opt.oscillatory_tol));
        states.push_back(roots);
    };
    record(speeds.front(), cur);
    for (std::size_t i = 0; i + 1 < speeds.size(); ++i) {
        std::vector<cdouble> pred(n);
        for (int j = 0; j < n; ++j) pred[j] = predict(res.modes[j], cur, j, speeds[i + 1], speeds, i);
        cur = tr.step(speeds[i + 1], cur, pred);
        record(speeds[i + 1], cur);
        if (opt.progress) opt.progress(i + 2, speeds.size());
    }

    if (opt.find_flutter_points) res.flutter_points = findFlutterPoints(res, opt);
    for (auto& fp : res.flutter_points) {
        if (fp.below_range) {
            tr.warnMessage(fmt::format("flutter ({}): mode {} is already unstable at the first speed V = {:.6g} m/s{}: "
                                       "its onset lies at or below it; lower the start of the speed range",
                                       toString(opt.method), fp.mode + 1, fp.V, fp.divergence ? " (divergence, f = 0)" : ""));
            continue;
        }
        // static divergence is located on the static stiffness itself (findDivergencePoints, merged below)
        if (fp.divergence) continue;
        const auto& pts = res.modes[fp.mode].points;
        const std::size_t i = static_cast<std::size_t>(fp.interval);
        if (fp.interval < 0 || i + 1 >= pts.size()) continue;
        fp.extrapolated = pts[i].extrapolated || pts[i + 1].extrapolated;
        if (!opt.refine_crossings) continue;
        // bracket [V_i, V_i+1] of this crossing on its branch; TOMS 748 on sigma(V), each evaluation a root
        // refined from the nearer bracketing root with the prediction interpolated in V
        const double Va = pts[i].V, Vb = pts[i + 1].V;
        const Root ra = states[i][fp.mode], rb = states[i + 1][fp.mode];
        Root last = rb;
        std::string why;
        const std::function<double(double)> fun = [&](double V) {
            const double t = (V - Va) / (Vb - Va);
            const Root& near = t < 0.5 ? ra : rb;
            const cdouble sp = ra.s + t * (rb.s - ra.s);
            const Root rm = tr.single(V, near, sp);
            if (!rm.converged || mac(rm.q, near.q) < 0.5) {
                why = fmt::format("the root at V = {:.6g} m/s {}", V,
                                  rm.converged ? "jumped to another mode (MAC < 0.5)" : "did not converge");
                return kNaN;
            }
            last = rm;
            return rm.s.real();
        };
        const double fa = pts[i].sigma, fb = pts[i + 1].sigma;
        RootOptions ro;
        ro.x_tol_rel = opt.crossing_tolerance;
        ro.max_iterations = 60;
        RootResult rr = findRoot(fun, Va, Vb, fa, fb, ro);
        if (!rr.bracketed) {
            // no sign change of sigma although the stability changes: one end lies inside the neutral band (e.g. the
            // first speed is the flutter speed itself): the crossing is that end
            const double sa = std::abs(fa), sb = std::abs(fb);
            const double band = 0.5 * opt.neutral_g * std::max(std::abs(sa < sb ? ra.s.imag() : rb.s.imag()), res.omega_ref);
            if (std::min(sa, sb) <= band) {
                rr.x = sa < sb ? Va : Vb;
                rr.converged = true;
                last = sa < sb ? ra : rb;
            }
        }
        if (!rr.converged) {
            fp.converged = false;
            tr.warnMessage(fmt::format("flutter ({}): mode {} crossing near V = {:.6g} m/s: refinement failed ({}), "
                                       "using the interpolated value",
                                       toString(opt.method), fp.mode + 1, fp.V, why.empty() ? rr.message : why));
            continue;
        }
        fp.V = rr.x;
        fp.converged = true;
        const Root rm = tr.single(rr.x, last, last.s);
        fp.omega = rm.s.imag();
        fp.f_hz = fp.omega / (2.0 * kPi);
        if (rm.converged) fp.shape = normalised(rm.q);
        fp.extrapolated = SpeedSystem(model, rr.x, opt.method).extrapolated(std::max(fp.omega, 0.0));
    }
    if (opt.find_flutter_points) mergeDivergence(statics, inertia, res, opt, [&](std::string m) { tr.warnMessage(std::move(m)); });
    std::sort(res.flutter_points.begin(), res.flutter_points.end(),
              [](const FlutterPoint& x, const FlutterPoint& y) { return x.V < y.V; });
    return res;
}

}  // namespace whirl::flutter

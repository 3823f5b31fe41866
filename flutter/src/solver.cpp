// g-method and p-k flutter solvers with MAC tracking (see solver.hpp for the formulation).
#include "whirl/flutter/solver.hpp"

#include "whirl/error.hpp"
#include "whirl/parallel.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <limits>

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
            if (m.propellers[p].model->affine(V, H0, H1)) {
                addProjection(phiT, phi, H0, 1.0, A0_);
                addProjection(phiT, phi, H1, 1.0, A1_);
            } else {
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
            addProjection(phiT_[i], phi_[i], m_.propellers[general_[i]].model->H(V_, omega), 1.0, out);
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
            addProjection(phiT_[i], phi_[i], m_.propellers[general_[i]].model->dHdomega(V_, omega), 1.0, out);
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
    void quadratic(double omega, MatXc& C1, MatXc& C0) const {
        const bool general = !general_.empty() || (m_.aero && qinf_ > 0.0) || hyst_.cwiseAbs().maxCoeff() > 0.0;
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
            C1 = Dc_;
            C0 = Kc_ - A0_;
            C0 -= omega * iA1_;  // real scalar times the precomputed i A1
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
        bool chordOk = false;
        if (factored) {
            d = lu.solve(rhs);
            chordOk = d.allFinite() && stepSize(d) < kChordRatio * lastStep;
        }
        if (!chordOk) {
            const VecXc dTq = (2.0 * r.s) * (sys.M() * r.q) + C1 * r.q;
            J.topLeftCorner(n, n) = T;
            J.topRightCorner(n, 1) = dTq;
            J.bottomLeftCorner(1, n) = v.adjoint();
            J(n, n) = 0.0;
            lu.compute(J);
            factored = true;
            d = lu.solve(rhs);
        }
        if (!d.allFinite()) break;
        lastStep = stepSize(d);
        r.q += d.head(n);
        r.s += d(n);
        r.iterations = it;
        const double scale = std::max(std::abs(r.s), 1e-3);
        const double mismatch = std::abs(std::max(r.s.imag(), 0.0) - omega);
        if (std::abs(d(n)) < tol * scale && mismatch < std::max(tol * scale, 1e-12) &&
            d.head(n).norm() < 1e-6 * r.q.norm()) {
            r.converged = true;
            break;
        }
    }
    r.q = normalised(r.q);
    return r;
}

RootPoint toPoint(const SpeedSystem& sys, const Root& r) {
    RootPoint p;
    p.V = sys.V();
    p.sigma = r.s.real();
    p.omega = r.s.imag();
    p.f_hz = p.omega / (2.0 * kPi);
    p.g = p.omega > 0.0 ? 2.0 * p.sigma / p.omega : kNaN;
    p.k = sys.reducedFrequency(std::max(p.omega, 0.0));
    p.shape = r.q;
    p.converged = r.converged;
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
        for (std::size_t j = 0; j < n; ++j) {
            const Root& r = assigned[j];
            const double k = sys.reducedFrequency(std::max(r.s.imag(), 0.0));
            if (!r.converged) {
                ++res_.warnings;
                spdlog::warn("flutter ({}): mode {} at V = {:.6g} m/s, k = {:.4g} (f = {:.4g} Hz): iteration did not "
                             "converge in {} iterations",
                             toString(o_.method), j + 1, V, k, r.s.imag() / (2 * kPi), r.iterations);
            }
            const double link = mac(prev[j].q, r.q);
            if (link < o_.min_mac_warning) {
                ++res_.warnings;
                spdlog::warn("flutter ({}): mode {} at V = {:.6g} m/s, k = {:.4g}: weak tracking link (MAC {:.3f} to "
                             "the previous speed); refine the speed steps",
                             toString(o_.method), j + 1, V, k, link);
            }
        }
        return assigned;
    }

    // Single branch at speed V from a given state (used by the crossing refinement).
    Root single(double V, const Root& from, cdouble sPred) const {
        const SpeedSystem sys(m_, V, o_.method);
        return refine(sys, sPred, from.q, o_.max_iterations, o_.tolerance);
    }

    // Initial roots at the first speed: all roots of the frozen problem at a mean structural frequency,
    // assigned to the structural modes by MAC, then refined.
    std::vector<Root> start(double V) {
        const SpeedSystem sys(m_, V, o_.method);
        VecXd w;
        MatXd phi;
        structuralModes(m_, w, phi);
        const int n = m_.size();
        VecXc s;
        MatXc q;
        sys.allRoots(w.mean(), s, q);
        // the n candidates with the largest frequency (Im s) are the oscillatory roots of the n modes
        std::vector<int> idx(2 * n);
        for (int i = 0; i < 2 * n; ++i) idx[i] = i;
        std::sort(idx.begin(), idx.end(), [&](int a, int b) { return s(a).imag() > s(b).imag(); });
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

private:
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

std::vector<FlutterPoint> findFlutterPoints(const FlutterResult& r) {
    std::vector<FlutterPoint> pts;
    for (const auto& b : r.modes) {
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const RootPoint &a = b.points[i], &c = b.points[i + 1];
            const bool useG = a.omega > 0.0 && c.omega > 0.0;
            const double ya = useG ? a.g : a.sigma, yc = useG ? c.g : c.sigma;
            if (!((ya < 0.0 && yc >= 0.0) || (ya >= 0.0 && yc < 0.0)) || ya == yc) continue;
            if (ya == 0.0 && i > 0) continue;  // counted at the previous interval
            const double t = -ya / (yc - ya);
            FlutterPoint fp;
            fp.mode = b.index;
            fp.V = a.V + t * (c.V - a.V);
            fp.omega = a.omega + t * (c.omega - a.omega);
            fp.f_hz = fp.omega / (2.0 * kPi);
            fp.onset = yc >= 0.0;
            pts.push_back(fp);
        }
    }
    std::sort(pts.begin(), pts.end(), [](const FlutterPoint& x, const FlutterPoint& y) { return x.V < y.V; });
    return pts;
}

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
    Tracker tr(model, opt, res);
    const int n = model.size();
    res.modes.resize(n);
    for (int j = 0; j < n; ++j) res.modes[j].index = j;

    std::vector<Root> cur = tr.start(speeds.front());
    std::vector<std::vector<Root>> states;  // per speed, for the crossing refinement
    states.reserve(speeds.size());
    auto record = [&](double V, const std::vector<Root>& roots) {
        const SpeedSystem sys(model, V, opt.method);
        for (int j = 0; j < n; ++j) res.modes[j].points.push_back(toPoint(sys, roots[j]));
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

    res.flutter_points = findFlutterPoints(res);
    if (opt.refine_crossings) {
        for (auto& fp : res.flutter_points) {
            // bracket [V_i, V_i+1] of this crossing on its branch; regula falsi (Illinois) on sigma(V)
            const auto& pts = res.modes[fp.mode].points;
            std::size_t i = 0;
            while (i + 1 < pts.size() && !(pts[i + 1].V >= fp.V)) ++i;
            if (i + 1 >= pts.size()) continue;
            double Va = pts[i].V, Vb = pts[i + 1].V, fa = pts[i].sigma, fb = pts[i + 1].sigma;
            if (fa * fb > 0.0) continue;
            Root ra = states[i][fp.mode], rb = states[i + 1][fp.mode];
            bool ok = true;
            // Illinois: (Va, fa) and (Vb, fb) bracket the zero; b is always the latest evaluation
            for (int it = 0; it < 60 && std::abs(Vb - Va) > opt.crossing_tolerance * std::max(Va, Vb) && fb != 0.0;
                 ++it) {
                const double Vm = (fb * Va - fa * Vb) / (fb - fa);
                const double t = (Vm - Va) / (Vb - Va);
                const cdouble sp = ra.s + t * (rb.s - ra.s);
                const Root& near = t < 0.5 ? ra : rb;
                const Root rm = tr.single(Vm, near, sp);
                if (!rm.converged || mac(rm.q, near.q) < 0.5) {
                    ok = false;
                    break;
                }
                const double fm = rm.s.real();
                if (fm * fb < 0.0) {
                    Va = Vb; fa = fb; ra = rb;
                } else {
                    fa /= 2.0;
                }
                Vb = Vm; fb = fm; rb = rm;
            }
            if (!ok) {
                spdlog::warn("flutter ({}): mode {} crossing near V = {:.6g} m/s: refinement failed, using the "
                             "interpolated value",
                             toString(opt.method), fp.mode + 1, fp.V);
                continue;
            }
            fp.V = Vb;
            fp.omega = rb.s.imag();
            fp.f_hz = fp.omega / (2.0 * kPi);
        }
        std::sort(res.flutter_points.begin(), res.flutter_points.end(),
                  [](const FlutterPoint& x, const FlutterPoint& y) { return x.V < y.V; });
    }
    return res;
}

}  // namespace whirl::flutter

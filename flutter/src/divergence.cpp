// Static divergence on the static stiffness of the flutter equation (divergence.hpp).
#include "divergence.hpp"

#include "flutter_system.hpp"
#include "refinement.hpp"

#include "whirl/error.hpp"
#include "whirl/roots.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace whirl::flutter {

namespace detail {

StaticStiffness::StaticStiffness(const ModalModel& m) : m_(m) {
    // eigenvalues within 1e-9 of the structure's largest stiffness eigenvalue are zero (rigid-body modes
    // without aerodynamic stiffness): they count for neither sign
    const Eigen::SelfAdjointEigenSolver<MatXd> es(0.5 * (m.K + m.K.transpose()), Eigen::EigenvaluesOnly);
    band_ = 1e-9 * (es.eigenvalues().size() ? es.eigenvalues().cwiseAbs().maxCoeff() : 0.0);
}

StaticInertia StaticStiffness::at(double V) const {
    StaticInertia r;
    const FlutterTerms sys(m_, V);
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

void warnUnheldRigidModes(const ModalModel& model, const std::vector<double>& speeds, const FlutterResult& res, const Warn& warn) {
    VecXd w;
    MatXd phi;
    structuralModes(model, w, phi);
    const double w2max = w.size() ? w.cwiseAbs2().maxCoeff() : 0.0;
    for (int j = 0; j < w.size(); ++j) {
        if (w(j) > 1e-6 * std::sqrt(w2max)) continue;
        double held = 0.0;
        for (double V : {speeds.front(), speeds.back()}) {
            bool h = false;
            const MatXd T0 = FlutterTerms(model, V).staticStiffness(h);
            held = std::max(held, std::abs(phi.col(j).dot(T0 * phi.col(j))));
        }
        if (held > 1e-12 * w2max) continue;
        Eigen::Index c = 0;
        phi.col(j).cwiseAbs().maxCoeff(&c);
        warn(fmt::format("flutter ({}): structural mode {} has zero frequency (a rigid-body mode; largest in model coordinate {}) "
                         "and nothing holds it (no structural, aerodynamic or propeller stiffness at {:.6g}..{:.6g} m/s): its "
                         "roots stay at s = 0, where the sign of sigma is round-off; remove rigid-body modes or give them the "
                         "aerodynamics that act on them",
                         toString(res.method), j + 1, c + 1, speeds.front(), speeds.back()));
    }
}

void mergeDivergence(const StaticStiffness& st, const std::vector<StaticInertia>& in, FlutterResult& res, const SolverOptions& opt,
                     const Warn& warn) {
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

}  // namespace detail

std::vector<FlutterPoint> findDivergencePoints(const ModalModel& model, const FlutterResult& r, const SolverOptions& opt) {
    const detail::StaticStiffness st(model);
    std::vector<detail::StaticInertia> in;
    in.reserve(r.speeds.size());
    for (double v : r.speeds) in.push_back(st.at(v));
    return detail::divergencePoints(st, in, r, opt);
}

}  // namespace whirl::flutter

// Mode tracking over the speeds (tracker.hpp).
#include "tracker.hpp"

#include "whirl/parallel.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>

namespace whirl::flutter::detail {

std::vector<Root> Tracker::step(double V, const std::vector<Root>& prev, const std::vector<cdouble>& sPred) {
    const std::unique_ptr<const FlutterSystem> system = makeSystem(m_, V, o_.method);
    const FlutterSystem& sys = *system;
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

Root Tracker::single(double V, const Root& from, cdouble sPred) const {
    const std::unique_ptr<const FlutterSystem> system = makeSystem(m_, V, o_.method);
    const FlutterSystem& sys = *system;
    return refine(sys, sPred, from.q, o_.max_iterations, o_.tolerance);
}

std::vector<Root> Tracker::start(double V) {
    const GMethodSystem exact(m_, V);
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

void Tracker::warn(std::string msg) {
    spdlog::warn("{}", msg);
    ++res_.warnings;
    res_.warning_messages.push_back(std::move(msg));
}

void Tracker::takeUnstableRealRoots(const FlutterSystem& sys, std::vector<Root>& roots) const {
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

void Tracker::rescue(const FlutterSystem& sys, std::size_t j, const std::vector<Root>& prev, const std::vector<cdouble>& sPred,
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

}  // namespace whirl::flutter::detail

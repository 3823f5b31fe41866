// The linearisation of the propeller about its steady state (PropellerSimulation::linearize): central differences of
// the Simbody System at n_azimuth instants of a revolution, expanded in rotor harmonics (PeriodicLinearization).
// SimTK translation unit: no Eigen here.
#include <algorithm>
#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "propeller_sim_impl.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

PeriodicLinearization PropellerSimulation::linearize(int n_azimuth) const {
    const Impl& m = *impl_;
    constexpr int H = PeriodicLinearization::kMaxHarmonic;
    if (n_azimuth < 2 * H + 3) throw Error(fmt::format("linearize: need n_azimuth >= {} (got {})", 2 * H + 3, n_azimuth));
    const Steady& st = steady();
    // the hub input u = (q, q', q'') at the instant evaluated: a constant "motion" that returns it
    auto input = std::make_shared<std::array<double, 18>>();
    HubMotion hm;
    hm.eval = [input](double, double q[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) {
            q[i] = (*input)[i];
            qd[i] = (*input)[6 + i];
            qdd[i] = (*input)[12 + i];
        }
    };
    const std::unique_ptr<PropellerSystem> sys = m.makeSystem(m.allBlades(), hm, st);
    PropellerSystem& b = *sys;
    State& s = b.state;
    const Vector y0 = s.getY();  // the steady state: chain joints at their equilibrium, zero speeds, z = 0
    // the free entries of Y, each once (FreeStates, unscaled): the chain joints' angles and speeds, then the z states
    const std::vector<int> freeY = freeStates(b, 1.0, m.prop.omega).y;
    // central-difference steps: 1e-6 rad and rad/s; the z states are scaled, z = (eta - eta_ss) / eta_unit and
    // (a - alpha_ss) / alpha_unit, so 1e-6 of eta and of a. The z entries come last, force by force (freeStates)
    std::vector<double> step(freeY.size(), 1e-6);
    std::size_t pos = freeY.size();
    for (const BladeForce* f : b.prop->force) pos -= f->numZ();
    for (const BladeForce* f : b.prop->force)
        for (int k = 0; k < f->numZ(); ++k) step[pos++] = k < 2 * f->data().n_modes ? 1e-6 / m.set.eta_unit : 1e-6 / m.set.alpha_unit;
    const int nx = static_cast<int>(freeY.size());
    PeriodicLinearization L;
    L.nx = nx;
    L.omega = m.prop.omega;
    L.n_azimuth = n_azimuth;
    // x' (free entries of Y') and the hub loads at time t, state y, input *input
    std::vector<double> xd(nx);
    std::array<double, 6> load{};
    auto evaluate = [&](double t, const Vector& y) {
        s.setTime(t);  // (invalidates what was realized with the previous input, at the same time too)
        s.updY() = y;
        b.system.prescribe(s);
        b.system.realize(s, Stage::Acceleration);
        const Vector& yd = s.getYDot();
        for (int k = 0; k < nx; ++k) xd[k] = yd[freeY[k]];
        load = b.hubLoads(s);
        m.mirrorLoads(load);
        ++L.realizations;
    };
    const int M = n_azimuth;
    const double period = 2 * Pi / m.prop.omega;
    // samples of A, B, C, D (real) at t_j = j period / M
    std::vector<std::vector<double>> As(M), Bs(M), Cs(M), Ds(M);
    for (int j = 0; j < M; ++j) {
        const double t = period * j / M;
        input->fill(0.0);
        std::vector<double>& A = As[j];
        std::vector<double>& Bj = Bs[j];
        std::vector<double>& Cj = Cs[j];
        std::vector<double>& Dj = Ds[j];
        A.assign(static_cast<std::size_t>(nx) * nx, 0.0);
        Cj.assign(static_cast<std::size_t>(6) * nx, 0.0);
        Bj.assign(static_cast<std::size_t>(nx) * 18, 0.0);
        Dj.assign(6 * 18, 0.0);
        Vector y = y0;
        std::vector<double> xp(nx);
        std::array<double, 6> lp{};
        for (int k = 0; k < nx; ++k) {
            const double h = step[k];
            y[freeY[k]] = y0[freeY[k]] + h;
            evaluate(t, y);
            xp = xd;
            lp = load;
            y[freeY[k]] = y0[freeY[k]] - h;
            evaluate(t, y);
            y[freeY[k]] = y0[freeY[k]];
            for (int i = 0; i < nx; ++i) A[static_cast<std::size_t>(i) * nx + k] = (xp[i] - xd[i]) / (2 * h);
            for (int i = 0; i < 6; ++i) Cj[static_cast<std::size_t>(i) * nx + k] = (lp[i] - load[i]) / (2 * h);
        }
        for (int k = 0; k < 18; ++k) {
            const double h = 1e-6;  // m, rad; m/s, rad/s; m/s^2, rad/s^2
            (*input)[k] = h;
            evaluate(t, y0);
            xp = xd;
            lp = load;
            (*input)[k] = -h;
            evaluate(t, y0);
            (*input)[k] = 0.0;
            for (int i = 0; i < nx; ++i) Bj[static_cast<std::size_t>(i) * 18 + k] = (xp[i] - xd[i]) / (2 * h);
            for (int i = 0; i < 6; ++i) Dj[i * 18 + k] = (lp[i] - load[i]) / (2 * h);
        }
    }
    L.A = As[0];
    double amax = 0, adev = 0;
    for (double a : L.A) amax = std::max(amax, std::abs(a));
    for (int j = 1; j < M; ++j)
        for (std::size_t k = 0; k < L.A.size(); ++k) adev = std::max(adev, std::abs(As[j][k] - L.A[k]));
    L.a_variation = amax > 0 ? adev / amax : 0.0;
    // harmonics X_m = (1/M) sum_j X(t_j) e^{-i m Omega t_j}, m = -M/2..M/2 (those beyond H: the remainder)
    auto harmonic = [&](const std::vector<std::vector<double>>& X, int mh) {
        std::vector<std::complex<double>> c(X[0].size(), 0.0);
        for (int j = 0; j < M; ++j) {
            const std::complex<double> e = std::polar(1.0 / M, -2 * Pi * mh * j / M);
            for (std::size_t k = 0; k < c.size(); ++k) c[k] += e * X[j][k];
        }
        return c;
    };
    auto split = [&](const std::vector<std::complex<double>>& c, int rows, int cols, int stride, int off,
                     std::vector<std::complex<double>>& out) {  // columns off..off+cols-1 of a rows x stride block
        out.assign(static_cast<std::size_t>(rows) * cols, 0.0);
        for (int i = 0; i < rows; ++i)
            for (int k = 0; k < cols; ++k) out[static_cast<std::size_t>(i) * cols + k] = c[static_cast<std::size_t>(i) * stride + off + k];
    };
    auto largest = [](const std::vector<std::complex<double>>& v) {
        double x = 0;
        for (const auto& e : v) x = std::max(x, std::abs(e));
        return x;
    };
    for (int i = 0; i < 3; ++i) {
        L.B[i].resize(2 * H + 1);
        L.D[i].resize(2 * H + 1);
    }
    L.C.resize(2 * H + 1);
    // the largest kept and the largest dropped coefficient of B, C and D, the q', q'' blocks of B and D weighted by
    // Omega, Omega^2 (their weight in H near the rotor frequency: one unit per hub displacement); a block that is
    // physically zero (e.g. D of a rigid rotor in vacuum) then holds only round-off of the others' size
    std::array<double, 3> kept{}, dropped{};
    const int mtop = M / 2;
    std::vector<std::complex<double>> blk;
    for (int mh = -mtop; mh <= mtop; ++mh) {
        if (M % 2 == 0 && mh == -mtop) continue;  // the Nyquist harmonic once
        const auto hb = harmonic(Bs, mh), hc = harmonic(Cs, mh), hd = harmonic(Ds, mh);
        const bool keep = std::abs(mh) <= H;
        std::array<double, 3>& acc = keep ? kept : dropped;
        for (int i = 0; i < 3; ++i) {
            const double wt = std::pow(m.prop.omega, i);
            split(hb, nx, 6, 18, 6 * i, blk);
            acc[0] = std::max(acc[0], wt * largest(blk));
            if (keep) L.B[i][mh + H] = blk;
            split(hd, 6, 6, 18, 6 * i, blk);
            acc[2] = std::max(acc[2], wt * largest(blk));
            if (keep) L.D[i][mh + H] = blk;
        }
        acc[1] = std::max(acc[1], largest(hc));
        if (keep) L.C[mh + H] = hc;
    }
    for (int k = 0; k < 3; ++k)
        if (kept[k] > 0) L.harmonic_remainder = std::max(L.harmonic_remainder, dropped[k] / kept[k]);
    return L;
}

}  // namespace whirl::sim

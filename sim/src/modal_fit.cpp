// Matrix-pencil fit of damped exponentials (Eigen translation unit: no SimTK here, SPEC §9).
#include "whirl/sim/modal_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {

namespace {
double besselI0(double x) {  // power series, converges for all x (|x| <= ~50 needed here)
    double sum = 1, term = 1;
    const double q = 0.25 * x * x;
    for (int k = 1; k < 500; ++k) {
        term *= q / (double(k) * k);
        sum += term;
        if (term < 1e-17 * sum) break;
    }
    return sum;
}
}  // namespace

std::vector<double> lowpassFir(double pass_hz, double stop_hz, double A, double dt) {
    if (!(pass_hz > 0) || !(stop_hz > pass_hz) || !(dt > 0) || !(A > 20))
        throw Error(fmt::format("low-pass filter: need 0 < pass_hz < stop_hz, dt > 0, attenuation > 20 dB (got {:g}, {:g}, {:g}, {:g})",
                                pass_hz, stop_hz, dt, A));
    if (!(stop_hz < 0.5 / dt))
        throw Error(fmt::format("low-pass filter: the stop band ({:g} Hz) must start below Nyquist ({:g} Hz)", stop_hz, 0.5 / dt));
    // Kaiser's formulae (Oppenheim & Schafer, Discrete-Time Signal Processing, §7.5.3)
    const double dw = 2 * kPi * (stop_hz - pass_hz) * dt;
    int M = static_cast<int>(std::ceil((A - 8) / (2.285 * dw)));
    if (M % 2) ++M;
    const double beta = A > 50 ? 0.1102 * (A - 8.7) : A >= 21 ? 0.5842 * std::pow(A - 21, 0.4) + 0.07886 * (A - 21) : 0.0;
    const double fc = 0.5 * (pass_hz + stop_hz) * dt;  // cycles per sample
    std::vector<double> h(M + 1);
    double sum = 0;
    const double i0b = besselI0(beta);
    for (int n = 0; n <= M; ++n) {
        const double m = n - 0.5 * M, x = 2 * fc * m;
        const double sinc = m == 0 ? 1.0 : std::sin(kPi * x) / (kPi * x);
        const double r = 2.0 * n / M - 1.0;
        h[n] = 2 * fc * sinc * besselI0(beta * std::sqrt(std::max(0.0, 1 - r * r))) / i0b;
        sum += h[n];
    }
    for (double& v : h) v /= sum;
    return h;
}

ModalFitResult fitDampedModes(const std::vector<std::vector<double>>& signals, double dt, const ModalFitSettings& s) {
    using cd = std::complex<double>;
    if (signals.empty()) throw Error("modal fit: no signals");
    const std::size_t N0 = signals.front().size();
    for (const auto& x : signals)
        if (x.size() != N0) throw Error("modal fit: the signals need equal lengths");
    if (!(dt > 0)) throw Error("modal fit: need dt > 0");
    if (s.decimate < 1) throw Error("modal fit: decimate must be >= 1");
    if (!(s.pencil_fraction > 0 && s.pencil_fraction < 1)) throw Error("modal fit: pencil_fraction must lie in (0, 1)");
    const int nc = static_cast<int>(signals.size());
    ModalFitResult out;
    // 1. low-pass (valid convolution y'_n = sum_j h_j y_{n+j})
    std::vector<double> h{1.0};
    if (s.pass_hz > 0) {
        h = lowpassFir(s.pass_hz, s.stop_hz, s.attenuation_db, dt);
        if (s.stop_hz >= 0.5 / (dt * s.decimate))
            throw Error(fmt::format("modal fit: decimation by {} puts Nyquist ({:g} Hz) inside the low-pass' transition band (stop band "
                                    "from {:g} Hz)", s.decimate, 0.5 / (dt * s.decimate), s.stop_hz));
    } else if (s.decimate > 1) {
        throw Error("modal fit: decimation needs the low-pass (pass_hz, stop_hz)");
    }
    const int L = static_cast<int>(h.size());
    if (static_cast<int>(N0) < L + 16) throw Error(fmt::format("modal fit: {} samples are too few for a {}-tap filter", N0, L));
    const int Nf = static_cast<int>(N0) - L + 1;
    const int D = s.decimate;
    const int N = (Nf - 1) / D + 1;  // samples fitted per signal
    Eigen::MatrixXd y(nc, N);
    for (int c = 0; c < nc; ++c)
        for (int m = 0; m < N; ++m) {
            double acc = 0;
            const int n = m * D;
            for (int j = 0; j < L; ++j) acc += h[j] * signals[c][n + j];
            y(c, m) = acc;
        }
    out.filter_length = L;
    out.samples_fitted = N;
    out.dt_fitted = D * dt;
    // 2. stacked Hankel matrices and their SVD
    const int P = std::max(2, static_cast<int>(std::lround(s.pencil_fraction * N)));  // pencil parameter
    const int rows = N - P;
    if (rows < 2 || P < 2) throw Error(fmt::format("modal fit: {} samples are too few", N));
    Eigen::MatrixXd Y(nc * rows, P + 1);
    for (int c = 0; c < nc; ++c)
        for (int i = 0; i < rows; ++i)
            for (int j = 0; j <= P; ++j) Y(c * rows + i, j) = y(c, i + j);
    Eigen::BDCSVD<Eigen::MatrixXd> svd(Y, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    out.singular_values.assign(sv.data(), sv.data() + sv.size());
    if (!(sv(0) > 0)) throw Error("modal fit: the signals are zero");
    int M = s.order;
    if (M <= 0) {
        M = 0;
        while (M < sv.size() && M < s.max_order && sv(M) > s.sv_tolerance * sv(0)) ++M;
        // a real signal's oscillatory modes take two singular values each: an odd count usually cuts a pair,
        // which then returns as a spurious real pole; keep one more
        if (M % 2 && M < s.max_order && M < sv.size()) ++M;
    }
    if (M > P || M >= rows) throw Error(fmt::format("modal fit: order {} needs more samples (pencil {}, {} rows)", M, P, rows));
    out.order = M;
    // 3. shift invariance of the dominant right singular vectors: V1 Phi = V2 in least squares
    const Eigen::MatrixXd V = svd.matrixV().leftCols(M);
    const Eigen::MatrixXd V1 = V.topRows(P), V2 = V.bottomRows(P);
    const Eigen::MatrixXd Phi = V1.colPivHouseholderQr().solve(V2);
    Eigen::EigenSolver<Eigen::MatrixXd> es(Phi, false);
    const Eigen::VectorXcd z = es.eigenvalues();
    // 4. amplitudes: Vandermonde least squares per signal
    Eigen::MatrixXcd Vd(N, M);
    for (int k = 0; k < M; ++k) {
        cd p = 1.0;
        for (int m = 0; m < N; ++m) {
            Vd(m, k) = p;
            p *= z(k);
        }
    }
    const Eigen::MatrixXcd C = Vd.colPivHouseholderQr().solve(y.transpose().cast<cd>());  // M x nc
    const Eigen::MatrixXcd fit = Vd * C;
    out.residual = std::sqrt((fit.real() - y.transpose()).squaredNorm() / std::max(1e-300, y.squaredNorm()));
    // poles and amplitudes at the original rate: z_k = exp(s_k D dt), the filter's gain H(e^{s dt}) divided out
    for (int k = 0; k < M; ++k) {
        const cd sk = std::log(z(k)) / (D * dt);
        if (sk.imag() < 0) continue;  // the conjugate of another pole
        const bool real = sk.imag() == 0.0;
        FittedMode fm;
        fm.sigma = sk.real();
        fm.omega = sk.imag();
        fm.f_hz = fm.omega / (2 * kPi);
        fm.zeta = -fm.sigma / std::abs(sk);
        cd H = 0, zz = 1;
        const cd z1 = std::exp(sk * dt);
        for (int j = 0; j < L; ++j) {
            H += h[j] * zz;
            zz *= z1;
        }
        for (int c = 0; c < nc; ++c) {
            const cd a = C(k, c) / H * (real ? 1.0 : 2.0);
            fm.amplitude.push_back(a);
            fm.norm += std::norm(a);
        }
        fm.norm = std::sqrt(fm.norm);
        out.modes.push_back(fm);
    }
    std::sort(out.modes.begin(), out.modes.end(), [](const FittedMode& a, const FittedMode& b) { return a.f_hz < b.f_hz; });
    return out;
}

}  // namespace whirl::sim

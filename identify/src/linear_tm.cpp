// The TM of the linearised propeller in the frequency domain (identify.hpp: TmMethod::Linear, evaluateLinearTm).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/identify/identify.hpp"

namespace whirl::identify {

const char* toString(TmMethod m) { return m == TmMethod::Linear ? "linear" : "pulse"; }

TmMethod parseTmMethod(const std::string& s) {
    if (s == "pulse") return TmMethod::Pulse;
    if (s == "linear") return TmMethod::Linear;
    throw InputError("command line", 0, "--method", "must be one of pulse|linear", s);
}

double tmColumnDeviation(const std::vector<std::complex<double>>& H, const std::vector<std::complex<double>>& Href,
                         const std::vector<double>& freq, int j, double f_max) {
    if (H.size() != Href.size() || Href.size() != freq.size() * 36 || j < 0 || j > 5)
        throw Error("tmColumnDeviation: the TMs differ in size or the column is not 0..5");
    double num = 0, den = 0;
    for (std::size_t k = 0; k < freq.size() && freq[k] <= f_max + 1e-9; ++k)
        for (int i = 0; i < 6; ++i) {
            num = std::max(num, std::abs(H[(k * 6 + i) * 6 + j] - Href[(k * 6 + i) * 6 + j]));
            den = std::max(den, std::abs(Href[(k * 6 + i) * 6 + j]));
        }
    return den > 0 ? num / den : 0.0;
}

double tmColumnDeviation(const PointTM& a, const PointTM& b, int j, double f_max) {
    return tmColumnDeviation(a.H, b.H, b.freq, j, f_max);
}

std::vector<double> tmFrequencies(const PulseSettings& ps) {
    const std::size_t n = static_cast<std::size_t>(ps.samples() - 1);  // the pulse method's midpoint samples
    const double df = 1.0 / (ps.dt() * n);
    std::vector<double> f;
    for (std::size_t k = 0; k <= n / 2 && k * df <= ps.f_max * (1 + 1e-12); ++k) f.push_back(k * df);
    return f;
}

namespace {
using cd = std::complex<double>;
using MatC = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic>;

// Solve (s I + mHm) X = R in place of R, mHm = -Hm for an upper Hessenberg Hm: Gaussian elimination with partial
// pivoting between the two rows that hold column k (the only ones below the diagonal), then back substitution. O(n^2)
// per right-hand side. W: work matrix (n x n).
void solveShiftedHessenberg(const MatC& mHm, cd s, MatC& W, MatC& R) {
    const Eigen::Index n = mHm.rows();
    W = mHm;
    W.diagonal().array() += s;
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        if (std::abs(W(k + 1, k)) > std::abs(W(k, k))) {
            W.row(k).tail(n - k).swap(W.row(k + 1).tail(n - k));
            R.row(k).swap(R.row(k + 1));
        }
        if (W(k + 1, k) == cd(0)) continue;
        const cd l = W(k + 1, k) / W(k, k);
        W.row(k + 1).tail(n - k - 1) -= l * W.row(k).tail(n - k - 1);
        W(k + 1, k) = 0;
        R.row(k + 1) -= l * R.row(k);
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
        if (W(k, k) == cd(0))
            throw Error(fmt::format("linear TM: (i w - A) is singular at s = {:g}{:+g}i (an undamped blade state at this "
                                    "frequency)", s.real(), s.imag()));
        if (k + 1 < n) R.row(k) -= W.row(k).tail(n - k - 1) * R.bottomRows(n - k - 1);
        R.row(k) /= W(k, k);
    }
}
}  // namespace

LinearTm evaluateLinearTm(const sim::PeriodicLinearization& L, const std::vector<double>& freq) {
    constexpr int Hh = sim::PeriodicLinearization::kMaxHarmonic, nh = 2 * Hh + 1;
    const int nx = L.nx;
    auto complexMat = [](const std::vector<cd>& v, int r, int c, const char* what) {
        if (v.size() != static_cast<std::size_t>(r) * c) throw Error(fmt::format("linear TM: {} has the wrong size", what));
        MatC m(r, c);
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j) m(i, j) = v[static_cast<std::size_t>(i) * c + j];
        return m;
    };
    if (L.A.size() != static_cast<std::size_t>(nx) * nx || L.C.size() != nh)
        throw Error("linear TM: the linearisation has the wrong size");
    for (int i = 0; i < 3; ++i)
        if (L.B[i].size() != nh || L.D[i].size() != nh) throw Error("linear TM: the linearisation has the wrong size");
    // A = Q Hm Q^T once; the harmonics of B and C in the basis Q
    Eigen::MatrixXd A(nx, nx);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nx; ++j) A(i, j) = L.A[static_cast<std::size_t>(i) * nx + j];
    Eigen::MatrixXd Q;
    MatC mHm;  // -Hm, complex: the shifted matrix of every solve starts from it
    if (nx > 0) {
        Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(A);
        mHm = -Eigen::MatrixXd(hd.matrixH()).cast<cd>();
        Q = hd.matrixQ();
    }
    std::vector<MatC> QtB[3], D[3], CQ(nh);
    for (int i = 0; i < 3; ++i) {
        QtB[i].resize(nh);
        D[i].resize(nh);
    }
    for (int m = 0; m < nh; ++m) {
        for (int i = 0; i < 3; ++i) {
            const MatC b = complexMat(L.B[i][m], nx, 6, "B");
            QtB[i][m] = nx > 0 ? MatC(Q.transpose().cast<cd>() * b) : b;
            D[i][m] = complexMat(L.D[i][m], 6, 6, "D");
        }
        const MatC c = complexMat(L.C[m], 6, nx, "C");
        CQ[m] = nx > 0 ? MatC(c * Q.cast<cd>()) : c;
    }
    LinearTm out;
    if (nx > 0) {
        const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
        for (Eigen::Index k = 0; k < ev.size(); ++k)
            if (ev[k].real() > out.max_real_1_s) {
                out.max_real_1_s = ev[k].real();
                out.max_real_freq_hz = std::abs(ev[k].imag()) / (2 * M_PI);
            }
    }
    out.H.assign(freq.size() * 36, 0.0);
    MatC W, X[nh];
    std::array<double, 6> hmax{}, rmax{};  // per column: the largest entry of H and of the periodic remainder
    const cd I(0, 1);
    for (std::size_t f = 0; f < freq.size(); ++f) {
        const double w = 2 * M_PI * freq[f];
        for (int m = 0; m < nh; ++m) {  // X_m = (i (w + m Omega) I - A)^-1 B_m(w), in the basis Q
            X[m] = QtB[0][m] + (I * w) * QtB[1][m] - (w * w) * QtB[2][m];
            if (nx > 0) solveShiftedHessenberg(mHm, I * (w + (m - Hh) * L.omega), W, X[m]);
        }
        // the response at w + k Omega: sum over m of C_{k-m} X_m + D_k(w)
        for (int k = -2 * Hh; k <= 2 * Hh; ++k) {
            MatC R = MatC::Zero(6, 6);
            if (std::abs(k) <= Hh) R = D[0][k + Hh] + (I * w) * D[1][k + Hh] - (w * w) * D[2][k + Hh];
            for (int m = -Hh; m <= Hh; ++m)
                if (std::abs(k - m) <= Hh && nx > 0) R += CQ[k - m + Hh] * X[m + Hh];
            for (int j = 0; j < 6; ++j) {
                const double c = R.col(j).cwiseAbs().maxCoeff();
                if (k == 0) hmax[j] = std::max(hmax[j], c);
                else rmax[j] = std::max(rmax[j], c);
            }
            if (k == 0)
                for (int i = 0; i < 6; ++i)
                    for (int j = 0; j < 6; ++j) out.H[(f * 6 + i) * 6 + j] = R(i, j);
        }
    }
    for (int j = 0; j < 6; ++j)
        if (hmax[j] > 0) out.periodic_remainder = std::max(out.periodic_remainder, rmax[j] / hmax[j]);
    return out;
}

}  // namespace whirl::identify

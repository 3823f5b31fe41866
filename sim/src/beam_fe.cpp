// Rotating Timoshenko beam FE (see the derivation summary in whirl/sim/beam_fe.hpp).
#include "whirl/sim/beam_fe.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/generalized_eigen.hpp"

namespace whirl::sim {

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Mat6x12 = Eigen::Matrix<double, 6, 12>;

Matrix3d skew(const Vector3d& v) {
    Matrix3d s;
    s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return s;
}

// Gauss-Legendre, 5 points on [0,1]
const double kGx[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
const double kGw[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832, 0.1184634425280945};

// Section integral int rho W^T X W dA over a section with mass m, first moment m c, second moments Sigma
// (all in B, about the reference axis), W = [I, -[s]x].
Matrix6d sectionIntegral(const SectionMass& s, const Matrix3d& X) {
    const Vector3d mc = s.m * Vector3d(s.cg[0], s.cg[1], s.cg[2]);
    const Matrix3d Sig = toEigen(s.sigma);
    Matrix3d quad = Matrix3d::Zero();
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
            if (Sig(k, l) != 0.0) quad += Sig(k, l) * skew(Vector3d::Unit(k)) * X * skew(Vector3d::Unit(l));
    Matrix6d out;
    out.block<3, 3>(0, 0) = s.m * X;
    out.block<3, 3>(0, 3) = -X * skew(mc);
    out.block<3, 3>(3, 0) = skew(mc) * X;
    out.block<3, 3>(3, 3) = -quad;
    return out;
}

// Second-order centrifugal stiffness on the section rotations (per Omega^2), see header:
// int rho [sym(g s^T) - (g.s) I], g = [e3]x^2 (r e1 + s).
Matrix3d centrifugalRotationStiffness(const SectionMass& s, double r) {
    const Matrix3d O2 = skew(Vector3d::UnitZ()) * skew(Vector3d::UnitZ());
    const Vector3d mc = s.m * Vector3d(s.cg[0], s.cg[1], s.cg[2]);
    const Matrix3d Sig = toEigen(s.sigma);
    const Vector3d g0 = O2 * (r * Vector3d::UnitX());
    Matrix3d K = 0.5 * (g0 * mc.transpose() + mc * g0.transpose()) - g0.dot(mc) * Matrix3d::Identity();
    const Matrix3d OS = O2 * Sig;
    K += 0.5 * (OS + OS.transpose()) - OS.trace() * Matrix3d::Identity();
    return K;
}
}  // namespace

// Exact flexibility data of a uniform element of length L with section stiffness C (in B).
struct BeamModel::ElementKernel {
    double L;
    Matrix6d S, B, K22, TL;
    explicit ElementKernel(double len, const Matrix6d& C) : L(len) {
        S = C.inverse();
        B.setZero();
        B.block<3, 3>(3, 0) = skew(Vector3d::UnitX());
        TL = rigid(L);
        Matrix6d G = D(L);
        G = 0.5 * (G + G.transpose());
        K22 = G.inverse();
        K22 = 0.5 * (K22 + K22.transpose());
    }
    static Matrix6d rigid(double x) {
        Matrix6d T = Matrix6d::Identity();
        T.block<3, 3>(0, 3) = -x * skew(Vector3d::UnitX());
        return T;
    }
    // d(x) = D(x) a for the segment clamped at x = 0 under tip loads a = [F; M] at x = L.
    Matrix6d D(double x) const {
        const Matrix6d I = Matrix6d::Identity();
        const Matrix6d A1 = S * (x * I + (L * x - 0.5 * x * x) * B);
        const Matrix6d A2 = S * (0.5 * x * x * I + (0.5 * L * x * x - x * x * x / 6.0) * B);
        Matrix6d out;
        out.topRows<3>() = A1.topRows<3>() - skew(Vector3d::UnitX()) * A2.bottomRows<3>();
        out.bottomRows<3>() = A1.bottomRows<3>();
        return out;
    }
    Matrix6d Dprime(double x) const {
        const Matrix6d I = Matrix6d::Identity();
        const Matrix6d E = S * (I + (L - x) * B);
        const Matrix6d A1 = S * (x * I + (L * x - 0.5 * x * x) * B);
        Matrix6d out;
        out.topRows<3>() = E.topRows<3>() - skew(Vector3d::UnitX()) * A1.bottomRows<3>();
        out.bottomRows<3>() = E.bottomRows<3>();
        return out;
    }
    Mat6x12 N(double x) const {
        Mat6x12 n;
        const Matrix6d DK = D(x) * K22;
        n.leftCols<6>() = rigid(x) - DK * TL;
        n.rightCols<6>() = DK;
        return n;
    }
    Mat6x12 Nprime(double x) const {
        Matrix6d Tp = Matrix6d::Zero();
        Tp.block<3, 3>(0, 3) = -skew(Vector3d::UnitX());
        const Matrix6d DK = Dprime(x) * K22;
        Mat6x12 n;
        n.leftCols<6>() = Tp - DK * TL;
        n.rightCols<6>() = DK;
        return n;
    }
    Matrix12d stiffness() const {
        Eigen::Matrix<double, 6, 12> E;
        E.leftCols<6>() = -TL;
        E.rightCols<6>() = Matrix6d::Identity();
        return E.transpose() * K22 * E;
    }
};

BeamModel::BeamModel(BladeMesh mesh) : mesh_(std::move(mesh)) {
    const int nn = nodeCount();
    if (nn < 2) throw Error("beam model needs at least one element");
    const int nd = 6 * nn;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nd, nd), K = M, Kc = M, G = M;
    // tension per Omega^2 at element ends, from the tip inwards
    const int ne = static_cast<int>(mesh_.elements.size());
    std::vector<double> t_end(ne + 1, 0.0);
    for (int e = ne - 1; e >= 0; --e) {
        const auto& el = mesh_.elements[e];
        t_end[e] = t_end[e + 1] + el.mass_B.m * 0.5 * (el.x2 * el.x2 - el.x1 * el.x1);
    }
    const Matrix3d O = skew(Vector3d::UnitZ());
    for (int e = 0; e < ne; ++e) {
        const auto& el = mesh_.elements[e];
        const double L = el.x2 - el.x1;
        if (!(L > 0)) throw Error("beam element of non-positive length");
        ElementKernel ker(L, toEigen(el.stiffness_B));
        const Matrix6d Ms = sectionIntegral(el.mass_B, Matrix3d::Identity());
        const Matrix6d Gs = sectionIntegral(el.mass_B, 2.0 * O);
        const Matrix6d Ks = sectionIntegral(el.mass_B, O * O);
        Matrix12d Me = Matrix12d::Zero(), Ge = Me, Kce = Me;
        for (int g = 0; g < 5; ++g) {
            const double x = kGx[g] * L, w = kGw[g] * L, r = el.x1 + x;
            const Mat6x12 n = ker.N(x), np = ker.Nprime(x);
            Me += w * n.transpose() * Ms * n;
            Ge += w * n.transpose() * Gs * n;
            Matrix6d Kloc = Ks;
            Kloc.block<3, 3>(3, 3) += centrifugalRotationStiffness(el.mass_B, r);
            Kce += w * n.transpose() * Kloc * n;
            const double T = t_end[e + 1] + el.mass_B.m * 0.5 * (el.x2 * el.x2 - r * r);
            const Eigen::Matrix<double, 2, 12> slope = np.middleRows<2>(1);  // u2', u3'
            Kce += w * T * slope.transpose() * slope;
        }
        const Matrix12d Ke = ker.stiffness();
        const int o = 6 * e;
        M.block<12, 12>(o, o) += Me;
        K.block<12, 12>(o, o) += Ke;
        Kc.block<12, 12>(o, o) += 0.5 * (Kce + Kce.transpose());
        G.block<12, 12>(o, o) += 0.5 * (Ge - Ge.transpose());
    }
    const int nf = nd - 6;
    M_ = M.bottomRightCorner(nf, nf);
    M_ = 0.5 * (M_ + M_.transpose());
    K_ = K.bottomRightCorner(nf, nf);
    K_ = 0.5 * (K_ + K_.transpose());
    Kc_ = Kc.bottomRightCorner(nf, nf);
    G_ = G.bottomRightCorner(nf, nf);
}

std::vector<double> BeamModel::tension(double omega) const {
    const int ne = static_cast<int>(mesh_.elements.size());
    std::vector<double> t(ne + 1, 0.0);
    for (int e = ne - 1; e >= 0; --e) {
        const auto& el = mesh_.elements[e];
        t[e] = t[e + 1] + omega * omega * el.mass_B.m * 0.5 * (el.x2 * el.x2 - el.x1 * el.x1);
    }
    return t;
}

Eigen::VectorXd BeamModel::solveStatic(const Eigen::VectorXd& f, double omega) const {
    if (f.size() != dofCount()) throw Error("solveStatic: load vector has the wrong size");
    return stiffness(omega).ldlt().solve(f);
}

double BeamModel::discretisedMass() const {
    double m = 0;
    for (const auto& el : mesh_.elements) m += el.mass_B.m * (el.x2 - el.x1);
    return m;
}

Eigen::Matrix<double, 6, 12> BeamModel::shape(int e, double xi) const {
    const auto& el = mesh_.elements.at(e);
    ElementKernel ker(el.x2 - el.x1, toEigen(el.stiffness_B));
    return ker.N(xi * (el.x2 - el.x1));
}

// ------------------------------------------------------------------------------------------------

const char* ModeEnergy::kind() const {
    const double v[4] = {flap, lag, torsion, axial};
    static const char* names[4] = {"flap", "lag", "torsion", "axial"};
    return names[std::max_element(v, v + 4) - v];
}

RealModes realModes(const BeamModel& beam, double omega, int n_modes) {
    const auto es = solveGeneralizedEigen(beam.stiffness(omega), beam.mass(), "blade modal analysis", "blade mass matrix");
    const int n = std::min<int>(n_modes, beam.dofCount());
    RealModes out;
    out.omega_n.resize(n);
    out.shapes = es.eigenvectors().leftCols(n);
    for (int i = 0; i < n; ++i) {
        const double l = es.eigenvalues()[i];
        if (l < 0)
            throw Error(fmt::format("blade is unstable at Omega = {:g} rad/s (mode {} has omega^2 = {:g})", omega, i + 1, l));
        out.omega_n[i] = std::sqrt(l);
    }
    return out;
}

namespace {
// Kinetic-energy fractions of a (complex) mode shape, by DOF group in the local section frame.
ModeEnergy classify(const BeamModel& beam, const Eigen::VectorXcd& phi) {
    const int n = beam.dofCount();
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < beam.nodeCount(); ++i) {
        const Matrix3d R = Eigen::AngleAxisd(-beam.mesh().node_beta[i], Vector3d::UnitX()).toRotationMatrix();
        Q.block<3, 3>(6 * (i - 1), 6 * (i - 1)) = R;
        Q.block<3, 3>(6 * (i - 1) + 3, 6 * (i - 1) + 3) = R;
    }
    const Eigen::VectorXcd ps = Q.transpose() * phi;  // components in S
    const Eigen::MatrixXd MS = Q.transpose() * beam.mass() * Q;
    // groups: 0 axial (u1), 1 lag (u2, th3), 2 flap (u3, th2), 3 torsion (th1)
    const int group[6] = {0, 1, 2, 3, 2, 1};
    double e[4] = {0, 0, 0, 0};
    for (int g = 0; g < 4; ++g) {
        Eigen::VectorXcd v = Eigen::VectorXcd::Zero(n);
        for (int i = 0; i < n; ++i)
            if (group[i % 6] == g) v[i] = ps[i];
        e[g] = std::abs((v.adjoint() * MS * v)(0, 0).real());
    }
    const double tot = e[0] + e[1] + e[2] + e[3];
    ModeEnergy me;
    me.axial = e[0] / tot;
    me.lag = e[1] / tot;
    me.flap = e[2] / tot;
    me.torsion = e[3] / tot;
    return me;
}
}  // namespace

ModalAnalysis analyseModes(const BeamModel& beam, double omega, int n_modes, double damping_ratio) {
    // The quadratic eigenproblem is solved in the basis of the lowest real modes of (K(omega), M):
    // the full state-space matrix spans ~1e12 in eigenvalue for stiff axial/shear DOFs, which costs the
    // non-symmetric solver its accuracy on the low modes. Coriolis coupling to the truncated modes changes the
    // kept frequencies by O((omega / omega_cut)^2); the basis is at least 60 modes or 3x the request.
    const int nb = std::min(beam.dofCount(), std::max(60, 3 * n_modes + 20));
    const RealModes rm = realModes(beam, omega, nb);
    const Eigen::MatrixXd& Phi = rm.shapes;  // mass-normalised
    const Eigen::MatrixXd Gr = Phi.transpose() * beam.coriolis(omega) * Phi;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * nb, 2 * nb);
    A.topRightCorner(nb, nb).setIdentity();
    A.bottomLeftCorner(nb, nb) = -Eigen::MatrixXd(rm.omega_n.array().square().matrix().asDiagonal());
    A.bottomRightCorner(nb, nb) = -Gr;
    A.bottomRightCorner(nb, nb).diagonal() -= 2.0 * damping_ratio * rm.omega_n;  // modal damping
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
    if (es.info() != Eigen::Success) throw Error("blade modal analysis: state-space eigenvalue solver failed");
    std::vector<int> idx;
    for (int i = 0; i < 2 * nb; ++i)
        if (es.eigenvalues()[i].imag() > 0) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return es.eigenvalues()[a].imag() < es.eigenvalues()[b].imag(); });
    ModalAnalysis out;
    out.omega = omega;
    const int nm = std::min<int>(n_modes, static_cast<int>(idx.size()));
    for (int k = 0; k < nm; ++k) {
        const std::complex<double> lam = es.eigenvalues()[idx[k]];
        BladeMode m;
        m.freq_hz = lam.imag() / (2 * kPi);
        m.damping_ratio = -lam.real() / std::abs(lam);
        const Eigen::VectorXcd eta = es.eigenvectors().col(idx[k]).head(nb);
        m.energy = classify(beam, Phi.cast<std::complex<double>>() * eta);
        m.kind = m.energy.kind();
        // the real shape of the dominant undamped mode
        int best = 0;
        eta.cwiseAbs().maxCoeff(&best);
        m.shape = Phi.col(best);
        out.modes.push_back(m);
    }
    return out;
}

}  // namespace whirl::sim

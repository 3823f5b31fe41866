// Chain blade data (Eigen translation unit; see whirl/sim/chain_blade.hpp for the discretisation).
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/generalized_eigen.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/chain_blade.hpp"

namespace whirl::sim {

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

Vec3 toVec(const Vector3d& v) { return {v[0], v[1], v[2]}; }
Mat3 toMat(const Matrix3d& m) {
    Mat3 o{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) o[i][j] = m(i, j);
    return o;
}
Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }

// Gauss-Legendre 8 points on [0,1]
const double kGx[8] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751,
                       0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681};
const double kGw[8] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810,
                       0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881};

// Integrate f(r, w) over [a, b], split at the stations (the description is linear between them).
template <class F>
void integrate(const BladeDefinition& blade, double a, double b, F f) {
    std::vector<double> cuts{a};
    for (const Station& s : blade.stations)
        if (s.r > a && s.r < b) cuts.push_back(s.r);
    cuts.push_back(b);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double x0 = cuts[k], x1 = cuts[k + 1];
        for (int g = 0; g < 8; ++g) f(x0 + (x1 - x0) * kGx[g], (x1 - x0) * kGw[g]);
    }
}
}  // namespace

ChainBladeData buildChainBlade(const BladeDefinition& blade, const AeroDefinition& aero, double collective,
                               int n_segments) {
    if (n_segments < 1) throw Error(fmt::format("the chain blade needs at least one segment (got {})", n_segments));
    ChainBladeData d;
    d.n_segments = n_segments;
    d.collective = collective;
    d.root_radius = blade.rootRadius();
    d.tip_radius = blade.tipRadius();
    const double r0 = blade.rootRadius(), h = blade.length() / n_segments;
    auto beta = [&](double r) { return collective + blade.twistAt(r); };
    const Vector3d e1 = Vector3d::UnitX();
    for (int i = 0; i < n_segments; ++i) {
        ChainBladeData::Segment sg;
        sg.r_in = r0 + i * h;
        sg.r_out = i + 1 == n_segments ? blade.tipRadius() : r0 + (i + 1) * h;
        sg.beta = beta(sg.r_in);
        // R_JS(r): section frame at r expressed in the joint frame J (both rotations about e1)
        auto R_JS = [&](double r) { return rotX(-(beta(r) - sg.beta)); };
        // mass properties about the joint point, in J
        double m = 0;
        Vector3d mx = Vector3d::Zero();
        Matrix3d I = Matrix3d::Zero();
        integrate(blade, sg.r_in, sg.r_out, [&](double r, double w) {
            const SectionMass s = blade.massAt(r);
            const Matrix3d R = R_JS(r);
            const Vector3d mc = s.m * (R * Vector3d(s.cg[0], s.cg[1], s.cg[2]));
            const Matrix3d Sig = R * toEigen(s.sigma) * R.transpose();
            const double x = r - sg.r_in;
            m += w * s.m;
            mx += w * (s.m * x * e1 + mc);
            // int rho (|p|^2 I - p p^T), p = x e1 + s
            I += w * (s.m * x * x * (Matrix3d::Identity() - e1 * e1.transpose()) + 2 * x * e1.dot(mc) * Matrix3d::Identity() -
                      x * (e1 * mc.transpose() + mc * e1.transpose()) + Sig.trace() * Matrix3d::Identity() - Sig);
        });
        sg.mass = m;
        sg.com = toVec(mx / m);
        sg.inertia = toMat(0.5 * (I + I.transpose()));
        // joint flexibility over [r_i - h/2, r_i + h/2] (root joint: from the root), rotational compliance
        const double a = i == 0 ? r0 : sg.r_in - 0.5 * h, b = std::min(sg.r_in + 0.5 * h, blade.tipRadius());
        Matrix3d F = Matrix3d::Zero();
        integrate(blade, a, b, [&](double r, double w) {
            const Matrix6d S = toEigen(blade.stiffnessAt(r)).inverse();
            const Matrix3d R = R_JS(r);
            F += w * R * S.block<3, 3>(3, 3) * R.transpose();
        });
        F = 0.5 * (F + F.transpose());
        Matrix3d K = F.inverse();
        sg.K = toMat(0.5 * (K + K.transpose()));
        d.segments.push_back(sg);
    }
    for (const AeroStrip& as : aeroStrips(blade, aero.n_strips)) {
        ChainBladeData::Strip st;
        st.geom = as;
        st.segment = std::clamp(static_cast<int>(std::floor((as.r - r0) / h)), 0, n_segments - 1);
        const auto& sg = d.segments[st.segment];
        const Matrix3d R = rotX(-(beta(as.r) - sg.beta));
        st.s1 = toVec(R.col(0));
        st.s2 = toVec(R.col(1));
        st.s3 = toVec(R.col(2));
        st.p = toVec((as.r - sg.r_in) * e1 + as.ac_offset * R.col(1));
        d.strips.push_back(st);
    }
    d.tip_point = {blade.tipRadius() - d.segments.back().r_in, 0, 0};
    d.tip_beta = beta(blade.tipRadius());
    return d;
}

std::vector<double> modalDampingMatrix(const std::vector<double>& Mv, const std::vector<double>& Kv, int n,
                                       double zeta, std::vector<double>& omega) {
    const Eigen::MatrixXd M = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(Mv.data(), n, n);
    const Eigen::MatrixXd K = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(Kv.data(), n, n);
    const auto es = solveGeneralizedEigen(0.5 * (K + K.transpose()), 0.5 * (M + M.transpose()), "chain blade: modal analysis of the "
                                          "linearised chain", "mass matrix");
    omega.resize(n);
    for (int i = 0; i < n; ++i) {
        const double l = es.eigenvalues()[i];
        if (!(l > 0)) throw Error(fmt::format("chain blade is unstable at its operating speed (mode {} has omega^2 = {:g})", i + 1, l));
        omega[i] = std::sqrt(l);
    }
    const Eigen::MatrixXd& Phi = es.eigenvectors();  // M-normalised
    const Eigen::VectorXd c = 2 * zeta * Eigen::Map<const Eigen::VectorXd>(omega.data(), n);
    const Eigen::MatrixXd MPhi = M * Phi;
    Eigen::MatrixXd C = MPhi * c.asDiagonal() * MPhi.transpose();
    C = 0.5 * (C + C.transpose());
    std::vector<double> out(n * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) out[i * n + j] = C(i, j);
    return out;
}

}  // namespace whirl::sim

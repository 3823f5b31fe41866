// Free (or constrained) modal analysis and linear statics of an airframe stick model.
#include "whirl/airframe/modal.hpp"

#include <Eigen/SparseCholesky>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "assembly.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/generalized_eigen.hpp"

namespace whirl::airframe {

int ModalResult::nodeIndex(int node_id) const {
    const auto it = std::find(node_ids.begin(), node_ids.end(), node_id);
    if (it == node_ids.end()) throw Error(fmt::format("airframe: node {} is not in the modal result", node_id));
    return static_cast<int>(it - node_ids.begin());
}

std::array<double, 6> ModalResult::nodeShape(int node_id, int mode) const {
    const int i = nodeIndex(node_id);
    std::array<double, 6> s{};
    for (int k = 0; k < 6; ++k) s[k] = shapes(6 * i + k, mode);
    return s;
}

int ModalResult::rigidModeCount(double max_rigid_hz) const {
    int n = 0;
    while (n < frequency_hz.size() && std::abs(frequency_hz(n)) < max_rigid_hz) ++n;
    return n;
}

AssembledMatrices assemble(const Model& model) {
    AssembledMatrices a;
    detail::assembleFull(model, a.K, a.M);
    return a;
}

ModalResult solveModes(const Model& model, const ModalOptions& options) {
    detail::SparseMatrix K, M;
    detail::assembleFull(model, K, M);
    const detail::Reduction red = detail::reduce(model, K, M);
    const int n = static_cast<int>(red.K.rows());
    if (n == 0) throw Error("airframe: the model has no free degree of freedom");
    const Eigen::MatrixXd Kd(red.K), Md(red.M);
    const double sigma = std::pow(2.0 * kPi * options.shift_hz, 2);
    // M phi = mu (K + sigma M) phi, mu = 1 / (lambda + sigma): B = K + sigma M is positive definite for any
    // structure without mechanisms, even free-free with massless DOFs.
    const Eigen::MatrixXd B = Kd + sigma * Md;
    const auto ges = solveGeneralizedEigen(
        Md, B, "airframe modal analysis", fmt::format("K + s M of the {} free DOFs (s = (2 pi shift_hz)^2 = {:.6g} 1/s^2)", n, sigma),
        "a mechanism, a DOF without stiffness and mass coupled only through links, or a mass matrix with negative inertia");
    const Eigen::VectorXd& mu = ges.eigenvalues();
    const double mu_max = mu.cwiseAbs().maxCoeff();
    // M positive semi-definite <=> every mu >= 0 (B is positive definite); a negative mu is a motion of negative
    // kinetic energy (an inertia tensor that is not positive semi-definite), which the filter below would drop
    // silently. Massless DOFs give mu = 0 to round-off (about 1e-16 mu_max).
    if (mu.minCoeff() < -1e-10 * mu_max)
        throw Error(fmt::format("airframe modal analysis: the mass matrix of the {} free DOFs is not positive semi-definite (a motion "
                                "of negative kinetic energy: generalised eigenvalue mu = {:.6g} of M phi = mu (K + s M) phi, largest "
                                "{:.6g}); check the concentrated masses' inertia tensors (each must be positive semi-definite)",
                                n, mu.minCoeff(), mu_max));
    std::vector<int> order;
    for (int i = n - 1; i >= 0; --i)  // mu descending = lambda ascending; mu ~ 0: massless DOFs (infinite f)
        if (mu(i) > 1e-13 * mu_max) order.push_back(i);
    std::vector<int> keep;
    for (int i : order) {
        const double lambda = 1.0 / mu(i) - sigma;
        const double f = std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2.0 * kPi);
        if (options.f_max_hz > 0.0 && f > options.f_max_hz) break;
        if (options.n_modes > 0 && static_cast<int>(keep.size()) >= options.n_modes) break;
        keep.push_back(i);
    }
    const int nm = static_cast<int>(keep.size());
    ModalResult r;
    r.n_dofs = n;
    for (const Node& nd : model.nodes) r.node_ids.push_back(nd.id);
    r.frequency_hz.resize(nm);
    r.eigenvalue.resize(nm);
    r.generalized_mass.resize(nm);
    r.generalized_stiffness.resize(nm);
    Eigen::MatrixXd phi(n, nm);
    for (int k = 0; k < nm; ++k) {
        Eigen::VectorXd v = ges.eigenvectors().col(keep[k]);
        const double gm = v.dot(Md * v);
        v /= std::sqrt(gm);
        phi.col(k) = v;
        const double lambda = 1.0 / mu(keep[k]) - sigma;
        r.eigenvalue(k) = lambda;
        r.frequency_hz(k) = std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2.0 * kPi);
        r.generalized_mass(k) = v.dot(Md * v);
        r.generalized_stiffness(k) = v.dot(Kd * v);
    }
    r.shapes = red.T * phi;
    return r;
}

Eigen::VectorXd solveStatic(const Model& model, const std::vector<NodalLoad>& loads) {
    detail::SparseMatrix K, M;
    detail::assembleFull(model, K, M);
    const detail::Reduction red = detail::reduce(model, K, M);
    const auto index = detail::nodeIndexMap(model);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
    for (const NodalLoad& l : loads) {
        const auto it = index.find(l.node);
        if (it == index.end()) throw Error(fmt::format("airframe: load on unknown node {}", l.node));
        for (int k = 0; k < 6; ++k) f(6 * it->second + k) += l.load[k];
    }
    Eigen::SimplicialLDLT<detail::SparseMatrix> ldlt(red.K);
    if (ldlt.info() != Eigen::Success)
        throw Error("airframe: static stiffness is singular (constrain all rigid-body motions)");
    const Eigen::VectorXd q = ldlt.solve(red.T.transpose() * f);
    if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() <= 0.0).any())
        throw Error("airframe: static stiffness is singular or indefinite (constrain all rigid-body motions)");
    return red.T * q;
}

}  // namespace whirl::airframe

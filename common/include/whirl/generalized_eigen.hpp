// One checked generalised symmetric eigen-solve for Whirl: A x = lambda B x with A symmetric and B symmetric
// positive definite (structural modes K phi = omega^2 M phi, the airframe's shifted M phi = mu (K + s M) phi).
//
// Eigen's GeneralizedSelfAdjointEigenSolver reduces the problem with the Cholesky factor of B but does not look
// at that factorisation's result: its info() reports only the tridiagonal QR of the reduced matrix, so a B that is
// singular or indefinite gives wrong eigenvalues reported as Success. Here B is factored first and a failed
// factorisation is a whirl::Error naming the problem, B, its size and its smallest and largest eigenvalues.
// Header-only: its users link Eigen3::Eigen themselves (whirl_common does not).
#pragma once

#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "whirl/error.hpp"

namespace whirl {

// `what` names the problem ("blade modal analysis"), `bName` the matrix B ("mass matrix M"); `hint` (may be
// empty) is appended to the error. Only the lower triangles of A and B are read, as Eigen does.
inline Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solveGeneralizedEigen(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                                                       const std::string& what, const std::string& bName,
                                                                                       const std::string& hint = {}) {
    if (Eigen::LLT<Eigen::MatrixXd>(B).info() != Eigen::Success || !B.allFinite()) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(B, Eigen::EigenvaluesOnly);
        const std::string range = B.allFinite() && es.info() == Eigen::Success
                                      ? fmt::format("smallest eigenvalue {:.6g}, largest {:.6g}", es.eigenvalues().minCoeff(),
                                                    es.eigenvalues().maxCoeff())
                                      : std::string("it has non-finite entries");
        throw Error(fmt::format("{}: {} ({} x {}) is not positive definite (its Cholesky factorisation failed; {}){}", what, bName,
                                B.rows(), B.cols(), range, hint.empty() ? "" : ": " + hint));
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(A, B, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (ges.info() != Eigen::Success) throw Error(fmt::format("{}: the eigenvalue iteration did not converge", what));
    return ges;
}

}  // namespace whirl

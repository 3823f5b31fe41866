// Linear Timoshenko beam finite elements for a rotating blade (Eigen). Do not include from a
// translation unit that uses `namespace SimTK` (SPEC §9): use whirl/sim/modal.hpp there.
//
// Element: the "exact" flexibility-based two-node Timoshenko element. For each element the 6x6
// section stiffness (any coupling, offsets, shear) is constant; the element flexibility is the exact
// tip flexibility of the clamped segment under end loads, and the shape functions are the exact
// static displacement fields under end loads (for an isotropic section they are the interdependent
// interpolation of Friedman & Kosmatka 1993). Hence the element is exact in statics under nodal loads
// for any mesh; the consistent mass, Coriolis and centrifugal matrices use the same shape functions.
//
// Rotating-frame equations (frame B rotating at Omega about e3, root clamped at radius x_root):
//   M q'' + (G(Omega) + D) q' + (K_e + K_c(Omega)) q = f
// with G = int N^T [2 int rho W^T [Omega]x W dA] N dx (Coriolis, skew),
//      K_c = K_G (steady centrifugal tension T(x) acting on the axis slopes u2', u3')
//          + K_Omega (int rho W^T [Omega]x^2 W: spin softening)
//          + K_c2 (steady centrifugal load times the second-order displacement of section points:
//                  the "propeller moment" on torsion and its offset couplings),
// W = [I, -[s]x] mapping node velocities to the velocity of a section point s.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "whirl/propeller/eigen.hpp"
#include "whirl/sim/blade_mesh.hpp"

namespace whirl::sim {

using propeller::Matrix6d;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

using propeller::fromEigen;
using propeller::toEigen;

class BeamModel {
public:
    explicit BeamModel(BladeMesh mesh);

    int nodeCount() const { return static_cast<int>(mesh_.node_r.size()); }
    int dofCount() const { return 6 * (nodeCount() - 1); }  // root node clamped
    const BladeMesh& mesh() const { return mesh_; }

    // Free-DOF matrices (root clamped). Index of node i (1..n-1), dof d: 6*(i-1)+d.
    const Eigen::MatrixXd& mass() const { return M_; }
    const Eigen::MatrixXd& elasticStiffness() const { return K_; }
    Eigen::MatrixXd centrifugalStiffness(double omega) const { return omega * omega * Kc_; }
    Eigen::MatrixXd coriolis(double omega) const { return omega * G_; }
    Eigen::MatrixXd stiffness(double omega) const { return K_ + omega * omega * Kc_; }

    // Steady centrifugal tension at the nodes (N) at speed omega.
    std::vector<double> tension(double omega) const;

    // Static displacement under nodal loads f (free DOFs) at speed omega.
    Eigen::VectorXd solveStatic(const Eigen::VectorXd& f, double omega = 0.0) const;

    // Total mass of the discretised blade and its radial first moment (for logging).
    double discretisedMass() const;

    // 6x12 shape-function matrix of element e at local coordinate xi in [0,1] (for tests/outputs).
    Eigen::Matrix<double, 6, 12> shape(int e, double xi) const;

private:
    struct ElementKernel;  // exact flexibility data of one element
    BladeMesh mesh_;
    Eigen::MatrixXd M_, K_, Kc_, G_;
};

// Classification of a mode by where its kinetic energy sits, in the local section frame S:
// flap (flatwise, along s3 with rotation about s2), lag (edgewise, along s2 / about s3),
// torsion (about s1), axial (along s1).
struct ModeEnergy {
    double flap = 0, lag = 0, torsion = 0, axial = 0;
    const char* kind() const;
};

struct BladeMode {
    double freq_hz = 0;        // damped frequency Im(lambda)/2pi
    double damping_ratio = 0;  // -Re(lambda)/|lambda|
    ModeEnergy energy;
    std::string kind;
    Eigen::VectorXd shape;     // real mode shape (free DOFs), mass-normalised, of the undamped non-gyroscopic problem
};

struct ModalAnalysis {
    double omega = 0;
    std::vector<BladeMode> modes;  // by increasing frequency
};

// Modal analysis at speed omega: the quadratic eigenproblem with Coriolis and modal damping
// (damping_ratio applied to each real mode of (K(omega), M)).
ModalAnalysis analyseModes(const BeamModel& beam, double omega, int n_modes, double damping_ratio);

// Real (undamped, Coriolis-free) modes of K(omega), M: the reduction basis for the multibody model.
struct RealModes {
    Eigen::VectorXd omega_n;     // rad/s
    Eigen::MatrixXd shapes;      // mass-normalised columns
};
RealModes realModes(const BeamModel& beam, double omega, int n_modes);

}  // namespace whirl::sim

// Shared by the propeller tests: the reference propeller (reference_propeller_file.hpp) and its rigid mass properties
// as discretised.
#pragma once

#include <cmath>

#include <Eigen/Dense>

#include "reference_propeller_file.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::test {

// Modal blades (3 modes) in vacuum at the nominal 40 deg pitch: the setting of the FE consistency checks.
inline sim::SimSettings modalInVacuum() {
    sim::SimSettings set;
    set.blades = sim::BladeModel::Modal;
    set.n_modes = 3;
    set.rho = 0.0;
    set.pitch_075 = 40 * kDegToRad;
    return set;
}

// Whole-propeller mass and inertia about the hub centre in the (non-rotating) hub frame P, summed from the
// blades' rigid properties of the FE discretisation (what the Simbody model carries).
struct RigidProps {
    double m = 0;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};
inline RigidProps rigidProps(const propeller::PropellerDefinition& p, double pitch075) {
    const sim::ModalBladeData d = sim::buildModalBlade(p.blade, p.aero, p.collectiveFor(pitch075), p.omega, 0);
    Eigen::Matrix3d IB;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) IB(i, j) = d.inertia[i][j];
    RigidProps r;
    for (int k = 0; k < p.n_blades; ++k) {
        const double psi = 2 * kPi * k / p.n_blades;
        Eigen::Matrix3d R;  // blade frame B_k in P (default sense)
        R.col(0) << 0, std::cos(psi), std::sin(psi);
        R.col(2) << -1, 0, 0;
        R.col(1) = R.col(2).cross(R.col(0));
        r.I += R * IB * R.transpose();
    }
    r.m = p.n_blades * d.mass;
    return r;
}

}  // namespace whirl::test

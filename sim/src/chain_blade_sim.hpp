// The chain blade in Simbody (private header of whirl_sim; SimTK types, never include next to Eigen).
// See whirl/sim/chain_blade.hpp for the discretisation.
#pragma once

#include <array>
#include <vector>

#include <Simbody.h>

#include "whirl/sim/chain_blade.hpp"
#include "whirl/sim/nonlinear_solve.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

class ChainForce;  // Force::Custom implementation: aerodynamic strips, damping, coupled joint stiffness

// One chain blade attached to `parent` (the hub). X_PB places the blade frame B (origin at the hub centre,
// e1 along the pitch axis) on the parent. Joint i is a Gimbal with MobilityLinearSprings on its three
// angles (the diagonal of the joint stiffness); the off-diagonal stiffness terms (coupled sections), the
// modal damping matrix and the strip aerodynamics are applied by one Force::Custom element. Nothing here
// assumes prescribed hub motion: the chain is fully two-way coupled to whatever carries it.
class ChainBlade {
public:
    ChainBlade(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
               SimTK::MobilizedBody& parent, const SimTK::Transform& X_PB, const ChainBladeData& data,
               const AeroDefinition& aero, double v, double rho);

    int nq() const { return 3 * static_cast<int>(joints_.size()); }
    const ChainBladeData& data() const { return d_; }
    const std::vector<SimTK::MobilizedBody::Gimbal>& joints() const { return joints_; }  // root first
    // joint angles (torsion, flap, lag per joint, root first); setJointAngles also zeroes the joint speeds
    void setJointAngles(SimTK::State& s, const std::vector<double>& q) const;
    std::vector<double> jointAngles(const SimTK::State& s) const;
    std::vector<double> jointAccelerations(const SimTK::State& s) const;  // needs Stage::Acceleration
    // tip deflection relative to the undeformed blade in the blade frame B, in the tip section axes:
    // flap (along s3, m), lag (along s2, m), torsion (about s1, rad)   (needs Stage::Position)
    std::array<double, 3> tip(const SimTK::State& s) const;
    std::vector<StripState> strips(const SimTK::State& s) const;  // needs Stage::Velocity
    // constant force (N) on the blade tip along the tip's undeformed s3 (flap), for pluck tests
    void setTipForce(SimTK::State& s, double f) const;

    // Equilibrium in the rotating frame: joint angles with zero joint speeds and zero joint accelerations,
    // at the state's time (no hub motion), by Newton (KINSOL). Leaves the solution in `s`.
    NonlinearResult solveEquilibrium(const SimTK::MultibodySystem& system, SimTK::State& s,
                                     const std::vector<double>& q0) const;
    // Linearised mass and stiffness matrices (3N x 3N, row-major) about the state's joint angles, zero speeds.
    void linearise(const SimTK::MultibodySystem& system, SimTK::State& s, std::vector<double>& M,
                   std::vector<double>& K) const;
    // State matrix A (2n x 2n, row-major, n = nq()) of the chain linearised about the state's joint angles at
    // zero joint speeds, x = (q, u): x' = A x with the carrier's motion as the state says (hub held: the blade
    // alone). Central differences of the joint q' and u' (Gimbal u = q', taken from Simbody, not assumed); every
    // force of the system enters (strips, joint stiffness and damping, centrifugal and Coriolis). Leaves `s` at
    // the reference joint angles, realized to Acceleration.
    std::vector<double> stateMatrix(const SimTK::MultibodySystem& system, SimTK::State& s) const;

private:
    ChainBladeData d_;
    SimTK::MobilizedBody parent_;
    SimTK::Transform X_PB_;
    std::vector<SimTK::MobilizedBody::Gimbal> joints_;
    ChainForce* force_ = nullptr;  // owned by Simbody
};

// Fill d.damping and d.omega_n: the chain's linearised modes in vacuum, spinning at omega (rad/s) about
// the undeformed chain, each damped with `zeta` (see chain_blade.hpp).
void prepareChainDamping(ChainBladeData& d, const AeroDefinition& aero, double omega, double zeta);

// The rotating blade frame B of blade k (azimuth 2 pi k / N) in the hub frame (default sense, minus_x).
SimTK::Rotation bladeFrameInHub(int k, int n_blades);

}  // namespace whirl::sim

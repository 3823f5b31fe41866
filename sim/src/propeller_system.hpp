// The multibody system of the prescribed-hub propeller (private header of whirl_sim; SimTK types, never include next
// to Eigen): the blades `blades` of the propeller in one Simbody System on a carrier whose motion is prescribed, and
// the System's free states (those that CVODE integrates and linearize() perturbs).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "hub_motion_sim.hpp"
#include "propeller_assembly.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// The blades `blades` of the propeller on a prescribed carrier, in one System (the blades are dynamically
// independent under prescribed hub motion, so disjoint blade groups may run in separate threads):
//   Ground --Bushing (6 DOF, Motion::Custom at position level: the hub motion)--> carrier --> PropellerAssembly.
struct PropellerSystem {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Bushing carrier;
    CarrierMotion* motion = nullptr;  // owned by Simbody
    std::unique_ptr<PropellerAssembly> prop;
    SimTK::State state;

    // eta_ref: the modal blades' reference modal coordinates, or the chain's initial joint angles (empty: undeformed);
    // alpha_ref, vi: the blade forces' lag-state references and frozen inflow (BladeForce)
    PropellerSystem(const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set, const std::vector<int>& blades,
                    const HubMotion& hm, const std::vector<double>& eta_ref, const std::vector<double>& alpha_ref,
                    const std::vector<double>& vi, const ChainBladeData* chain_data = nullptr);
    // integrate the smooth piece k of the hub motion next in s (HubMotion::breaks)
    void setPiece(SimTK::State& s, int k) const { motion->setPiece(s, k); }
    std::array<double, 6> hubLoads(const SimTK::State& s) const { return prop->hubLoads(matter, carrier, s); }
};

// The states CVODE integrates (StepPolicy::Bdf) and linearize() perturbs: the free entries of the System's Y = [q u z], everything but the
// prescribed carrier (Bushing) and hub (Pin): the chain blades' joint angles (rad) and joint speeds (rad/s), the
// modal blades' z states (modal coordinates, rates and lag states, already scaled: SimSettings::eta_unit,
// alpha_unit). The joint angles and speeds are scaled alike, x = (y - y_steady) / eta_unit, y_steady the
// state the run starts from (the steady state), so that the tolerances apply to the response as they do to the
// modal states (unscaled, the steady joint angles would set the relative tolerance). Ordered blade by blade,
// `block` states per blade: under the prescribed hub motion the blades are dynamically independent, so the
// Jacobian of the right-hand side is block diagonal, `blocks` blocks of block x block.
struct FreeStates {
    std::vector<int> y;          // Y index of each CVODE state
    std::vector<double> ref;     // x = (Y[y] - ref) / unit
    std::vector<double> unit;
    // the difference-quotient increment's floor sqrt(uround) typ (scaled units): joint angles the largest steady
    // joint angle of the blade, joint speeds that times the rotor speed; z states 0 (CVODE's own increment)
    std::vector<double> typ;
    int blocks = 0, block = 0;
};
FreeStates freeStates(const PropellerSystem& b, double joint_unit, double omega);

}  // namespace whirl::sim

// The Simbody propeller assembly (private header of whirl_sim; SimTK types, never include next to Eigen): the
// propeller (hub on a spin joint + blades, each with its blade force element or a chain) attached to any carrier body.
// Used by the prescribed-hub propeller (propeller_system.hpp) and by models whose carrier is free (the time-domain
// pylon, pylon_sim.cpp).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "blade_force.hpp"
#include "chain_blade_sim.hpp"
#include "hub_motion_sim.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// The propeller on a carrier body: carrier --Pin about x_P (frame X_CH on the carrier: hub centre, Pin z
// axis along x_P), Motion -Omega t (minus_x sense)--> hub --Weld--> blade k (k in `blades`, azimuth 2 pi k/N),
// rigid blade mass properties, one BladeForce each (modal or rigid), or chain blades. The hub body carries
// blades.size()/N of the hub's mass properties (and of the extra polar inertia), so that propellers made of
// disjoint blade groups add up to the whole propeller.
struct PropellerAssembly {
    SimTK::MobilizedBody::Pin hub;
    std::vector<SimTK::MobilizedBody::Weld> blade;
    std::vector<BladeForce*> force;                 // owned by Simbody
    std::vector<std::unique_ptr<ChainBlade>> chain;  // chain blades (then no `blade`, no `force`)
    std::vector<int> index;                          // blade numbers k

    // motion: the prescribed carrier's motion (nullptr: a free carrier, rigid or chain blades only). eta_ref, alpha_ref
    // and vi: the blade forces' references and frozen inflow (BladeForce); chain blades: eta_ref is ignored here
    // (initState sets the joint angles).
    PropellerAssembly(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& carrier,
                      const SimTK::Transform& X_CH, const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set,
                      const std::vector<int>& blades, const std::vector<double>& eta_ref, const std::vector<double>& alpha_ref,
                      const std::vector<double>& vi, const ChainBladeData* chain_data, const CarrierMotion* motion);
    // after realizeTopology: chain joint angles (eta_ref; empty = undeformed) and zero joint speeds
    void initState(SimTK::State& s, const std::vector<double>& eta_ref) const;
    // loads by the propeller on the carrier, about the hub centre, in the carrier frame C (needs Acceleration)
    std::array<double, 6> hubLoads(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& carrier,
                                   const SimTK::State& s) const;
    // tip deflection of the assembly's first blade (flap, lag, torsion), elastic part
    std::array<double, 3> tip(const SimTK::State& s, const ModalBladeData& d) const;
};

}  // namespace whirl::sim

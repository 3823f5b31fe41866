// The blade force element of the Simbody propeller (private header of whirl_sim; SimTK types, never include next to
// Eigen): one blade's strip aerodynamics and, for modal blades, its modal coordinates as z states of the
// GeneralForceSubsystem (Force::Custom), with the lag states of the unsteady lift.
#pragma once

#include <vector>

#include <Simbody.h>

#include "hub_motion_sim.hpp"
#include "whirl/sim/aero.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// Everything the element needs is fixed when it is built (the reference states eta_ref and alpha_ref, the frozen
// inflow vi); what changes lives in the State: the z states, and a lazy cache entry (Stage::Velocity) with the z
// derivatives that calcForce computes and realizeAcceleration hands to Simbody, and calcForce's workspace.
class BladeForce : public SimTK::Force::Custom::Implementation {
public:
    // motion: the prescribed carrier motion, needed by modal blades for the root accelerations (all mobilities
    // prescribed); nullptr for a free carrier, which only rigid blades support.
    // eta_ref: the modal coordinates the z states are deviations from (z = (eta - eta_ref) / eta_unit);
    // alpha_ref: the steady angle of attack of each strip, the reference of the lag states (empty: 0);
    // vi (Inflow::Momentum: one per strip, else empty): the frozen induced axial velocity v_i of each strip (m/s, fixed
    // in the blade frame B along e3 = -x of the hub: the air the strip sees moves at V + v_i along the rotor axis),
    // as PropellerSimulation::solveSteady computes them (SteadyState::strips[i].induced_velocity).
    BladeForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& root, const CarrierMotion* motion,
               const ModalBladeData& data, const AeroDefinition& aero, const SimSettings& set, std::vector<double> eta_ref,
               std::vector<double> alpha_ref, std::vector<double> vi);

    void realizeTopology(SimTK::State& s) const override;
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector&) const override;
    void realizeAcceleration(const SimTK::State& s) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    int nLag() const { return set_.unsteady_lift ? 2 * static_cast<int>(d_.strips.size()) : 0; }
    bool hasStates() const { return d_.n_modes + nLag() > 0; }
    // the force's z states (modal coordinates, their rates, lag states): numZ() entries from firstZ() of the
    // GeneralForceSubsystem's z (after realizeTopology)
    int firstZ() const { return hasStates() ? static_cast<int>(zstart_) : 0; }
    int numZ() const { return 2 * d_.n_modes + nLag(); }
    const ModalBladeData& data() const { return d_; }
    const std::vector<double>& inducedVelocity() const { return vi_; }

    // elastic coordinates from the z states
    void getEta(const SimTK::State& s, std::vector<double>& eta, std::vector<double>& etad) const;
    // lag angles a_i of the unsteady lift from the z states (2 per strip)
    void getLag(const SimTK::State& s, std::vector<double>& lag) const;

    struct Response {
        SimTK::Vec3 F, M;             // loads on the root body about its origin, in B
        std::vector<double> etadd;    // modal accelerations
        std::vector<double> lagdot;   // lag-state derivatives (unsteady lift)
        std::vector<StripState> strips;
    };
    // Everything at one state (needs Stage::Velocity), with eta/etad and the induced velocities vi given explicitly
    // (the steady-state solver's trial values; simulate: those of the z states and the element's own vi). lag: the lag
    // angles of the unsteady lift (nullptr: quasi-steady, as in the steady state where a_i = alpha).
    Response calcResponse(const SimTK::State& s, const std::vector<double>& eta, const std::vector<double>& etad,
                          const std::vector<double>& vi, bool want_strips, const std::vector<double>* lag = nullptr) const;
    // the same with the element's own induced velocities
    Response calcResponse(const SimTK::State& s, const std::vector<double>& eta, const std::vector<double>& etad,
                          bool want_strips, const std::vector<double>* lag = nullptr) const {
        return calcResponse(s, eta, etad, vi_, want_strips, lag);
    }

private:
    struct Workspace {
        SimTK::Vector zdot;                  // modal accelerations, then lag-state derivatives (unscaled)
        std::vector<double> eta, etad, lag;  // calcForce's: reused, no allocation per evaluation
    };

    SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody root_;
    const CarrierMotion* motion_;
    const ModalBladeData& d_;
    AeroDefinition aero_;
    SimSettings set_;
    std::vector<double> eta_ref_;
    std::vector<double> alpha_ref_;
    std::vector<double> vi_;              // frozen induced axial velocity per strip (Inflow::Momentum)
    mutable SimTK::ZIndex zstart_;        // set in realizeTopology (Simbody's const topology realization)
    mutable SimTK::CacheEntryIndex cache_;
};

}  // namespace whirl::sim

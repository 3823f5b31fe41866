// The steady momentum inflow of the blade strips (Inflow::Momentum, whirl/sim/sim_settings.hpp; private header of
// whirl_sim; SimTK types, never include next to Eigen).
#pragma once

#include <functional>
#include <vector>

#include <Simbody.h>

#include "blade_force.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

struct MomentumInflow {
    std::vector<double> vi;            // m/s, induced axial velocity v_i per strip
    int iterations = 0;                // outer (inflow / modal equilibrium) iterations
    double mean_induced_velocity = 0;  // m/s, annulus-area-weighted mean of v_i
    double mean_axial_induction = 0;   // mean v_i / V (0 at V = 0)
};

// Annulus momentum inflow at the steady state of the blade force f (its State s realized to Velocity): per strip
// N * axial force(v_i) = dT_momentum(v_i), alternated with the modal equilibrium (a fixed point: the inflow changes
// the loads, the deflection changes the strips). solveEta(vi) solves the modal equilibrium at the induced velocities
// vi into eta (modal blades; called before each inflow solve and once at the final v_i). Throws whirl::Error if the
// iteration does not converge.
MomentumInflow solveMomentumInflow(const BladeForce& f, const SimTK::State& s, const PropellerDefinition& prop,
                                   const SimSettings& set, const std::vector<double>& eta,
                                   const std::function<void(const std::vector<double>& vi)>& solveEta);

}  // namespace whirl::sim

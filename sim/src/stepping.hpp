// Stepping and sampling of one System of simulate() (private header of whirl_sim; SimTK types, never include next to
// Eigen): the System run from its state under its prescribed hub motion, the loads sampled at the output times, by
// each StepPolicy.
#pragma once

#include <functional>

#include <Simbody.h>

#include "propeller_system.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// The output times t_first + i dt_out (i < ns) and what is recorded at each: sample(s, i) with s the System's state
// at sample i, realized to Stage::Acceleration.
struct Sampling {
    double t_first = 0, dt_out = 0;
    int ns = 0;
    std::function<void(const SimTK::State& s, int i)> sample;
};

// Blades without states (rigid, quasi-steady): each sample's state prescribed and realized, no integrator.
void sampleWithoutStates(PropellerSystem& b, const Sampling& out);
// SUNDIALS CVODE BDF on the free states (StepPolicy::Bdf), exact stops at the breaks of the motion.
SimulationStats stepBdf(PropellerSystem& b, const HubMotion& motion, const SimSettings& set, double omega, const Sampling& out);
// RK-Merson with the step capped at the output interval and a stop at every output time (StepPolicy::Capped).
SimulationStats stepCapped(PropellerSystem& b, const SimSettings& set, const Sampling& out);
// RK-Merson's free steps, exact stops at the breaks of the motion, the samples from the steps' cubic Hermite
// interpolants (StepPolicy::Free).
SimulationStats stepFree(PropellerSystem& b, const HubMotion& motion, const SimSettings& set, const Sampling& out);

}  // namespace whirl::sim

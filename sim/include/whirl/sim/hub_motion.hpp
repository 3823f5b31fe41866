// The prescribed hub (carrier) motion of the time-domain propeller: q = [x, y, z, phi, theta, psi] in P and its
// derivatives as functions of time (plain types: no SimTK here; the Simbody side is sim/src/hub_motion_sim.hpp).
#pragma once

#include <array>
#include <functional>
#include <vector>

namespace whirl::sim {

// Prescribed carrier (hub) motion in P: q = [x, y, z, phi, theta, psi] and its derivatives at time t.
// Rotations are body-fixed x-y-z angles (small in practice).
struct HubMotion {
    std::function<void(double t, double q[6], double qd[6], double qdd[6])> eval;
    // Times (s, ascending) where the motion is not smooth (the raised cosine's acceleration jumps at its
    // edges), and the motion of each smooth piece continued to its closed ends: piece k lies between
    // breaks[k-1] and breaks[k] (piece 0 before breaks[0]); evalPiece(t, k, ...) = eval(t, ...) inside piece k.
    // The free-stepping integrator (StepPolicy::Free) stops exactly at each break and integrates every piece
    // with its own smooth motion, so no step straddles a jump. Empty: the motion is smooth.
    std::vector<double> breaks;
    std::function<void(double t, int piece, double q[6], double qd[6], double qdd[6])> evalPiece;
    static HubMotion none();
    // raised cosine A (1 - cos(2 pi (t - t0)/T)) / 2 on [t0, t0 + T] in DOF `dof` (0..5)
    static HubMotion raisedCosine(int dof, double amplitude, double width, double t0 = 0.0);
    // sum of harmonics q_j = amp_j sin(2 pi f_j t + phase_j)
    static HubMotion harmonic(const std::array<double, 6>& amp, const std::array<double, 6>& freq_hz,
                              const std::array<double, 6>& phase);
};

}  // namespace whirl::sim

// The time-domain multibody propeller (Simbody): carrier with prescribed 6-DOF hub motion, hub on a
// spin joint at constant Omega, blades welded to the hub at their pitch, each blade rigid or reduced to
// n modes of the rotating Timoshenko FE (modal coordinates are continuous states of a custom force
// element), strip-theory aerodynamic forces. Plain interface: no SimTK or Eigen types here.
//
// Frames: the simulation's ground frame is P at rest; the air moves at -V x_P. Hub loads are the loads by
// the propeller on the carrier (the structure), about the hub centre, in the carrier frame (P perturbed by
// the prescribed hub motion), order [Fx, Fy, Fz, Mx, My, Mz]: the hub-fixed frame of the identified loads
// stated in conventions.hpp ("The frame of the identified hub loads"), steady loads acting as follower loads.
// The propeller with rotation: plus_x is simulated as the mirror image (through the x-y plane of P) of the
// minus_x propeller: the hub motion is mirrored on input and the loads on output.
// The settings (whirl/sim/sim_settings.hpp) and the hub motion (whirl/sim/hub_motion.hpp) have headers of their own;
// the implementation is split by concept over sim/src (propeller_sim.cpp: this class's facade).
#pragma once

#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "whirl/sim/reference_description.hpp"
#include "whirl/sim/hub_motion.hpp"
#include "whirl/sim/nonlinear_solve.hpp"
#include "whirl/sim/sim_settings.hpp"

namespace whirl::sim {

// Integrator work of one simulate() call, summed over its blade groups (threads).
struct SimulationStats {
    long steps = 0;         // steps taken
    long attempts = 0;      // steps attempted (taken + rejected by the error control)
    long realizations = 0;  // realizations of the System (the right-hand-side evaluations, and more)
};

struct HubLoadSample {
    double t = 0;
    std::array<double, 6> load{};  // N, N m
    std::array<double, 3> tip{};   // blade 1 tip: flap (m), lag (m), torsion (rad), elastic only
};

struct StripState {
    double r = 0, alpha = 0, cl = 0, cd = 0;
    bool at_cl_max = false;
    double induced_velocity = 0;  // m/s, axial induced velocity v_i of the strip (0 unless Inflow::Momentum)
    double axial_force = 0;       // N, aerodynamic force of the strip (one blade) along the rotor axis,
                                  // positive in the thrust direction (+x_P)
};

// Steady operating point in axial flow (blade states in equilibrium in the rotating frame).
struct SteadyState {
    std::array<double, 6> load{};   // hub loads (P)
    double thrust = 0;              // N, along +x_P (= load Fx)
    double torque = 0;              // N m, aerodynamic torque opposing the rotation (> 0 absorbs power)
    double power = 0;               // W, torque * Omega
    std::vector<double> eta;        // modal coordinates of each blade (identical blades); chain blades:
                                    // the joint angles (torsion, flap, lag per joint, root first)
    std::vector<StripState> strips; // blade 1
    double max_abs_cl = 0;
    bool stalled = false;           // a strip at |C_L| = cl_max
    int iterations = 0;             // Newton (KINSOL) iterations
    double residual = 0;            // final residual, max norm (modal accelerations, 1/s^2; chain: joint rad/s^2)
    std::array<double, 3> tip{};    // blade tip steady elastic deflection: flap, lag, torsion
    // Inflow::Momentum: annulus-area-weighted means over the strips of v_i (m/s) and of a = v_i / V (0 at V = 0)
    double mean_induced_velocity = 0;
    double mean_axial_induction = 0;
    int inflow_iterations = 0;      // Inflow::Momentum: outer (inflow / modal equilibrium) iterations
    // The isolated blade linearised at this steady state, x' = A x, hub held, quasi-steady strips, the inflow
    // frozen; A is 2n x 2n row-major, by central differences (bladeAloneStability, trim.hpp, reads it). Modal
    // blades (n > 0): x = (eta, eta'), of the modal accelerations; chain blades: x = (joint angles, joint speeds),
    // of the Simbody chain's joint derivatives. Empty for rigid blades.
    std::vector<double> blade_state_matrix;
};

// The propeller linearised about its steady state under prescribed hub motion (PropellerSimulation::linearize),
// for the transfer matrix computed in the frequency domain:
//   x' = A x + B(t) u,   dF = C(t) x + D(t) u,   u = (q, q', q'') of the hub (6 + 6 + 6, P, SI, as HubMotion),
// x = the blade states of all N blades (chain blades: the free joint angles and speeds; modal blades: the scaled modal
// coordinates and their rates; the lag states of the unsteady lift), dF = the hub-load perturbation (as simulate()).
// Each blade's states live in its rotating blade frame and the hub is prescribed, so A is constant; B and C turn with
// the blades: periodic in t with the rotor period 2 pi / Omega. They are sampled at n_azimuth instants over one
// revolution by central differences of the Simbody System (every force and frame of simulate(), none assumed) and
// expanded in harmonics e^{i m Omega t}, |m| <= kMaxHarmonic. For N >= 3 identical blades in axial flow the hub loads
// are time-invariant (the multiblade, Coleman, argument): only the products of C and B harmonics with m + n = 0
// survive the sum over the blades, and
//   H(w) = sum_m C_{-m} (i (w + m Omega) I - A)^-1 B_m(w) + D_0(w),   B_m(w) = Bq_m + i w Bv_m - w^2 Ba_m
// (identify/, the linear method). The periodic remainder (m + n != 0) measures how well that holds.
struct PeriodicLinearization {
    static constexpr int kMaxHarmonic = 2;
    int nx = 0;                 // blade states (all blades)
    double omega = 0;           // rad/s, rotor speed: the period of B, C, D is 2 pi / omega
    int n_azimuth = 0;          // samples over one revolution
    std::vector<double> A;      // nx x nx, row-major (1/s or 1/s^2 per state unit)
    // per harmonic m = -kMaxHarmonic..kMaxHarmonic (index m + kMaxHarmonic), complex, row-major; [0..2]: q, q', q''
    std::vector<std::vector<std::complex<double>>> B[3];  // nx x 6
    std::vector<std::vector<std::complex<double>>> C;     // 6 x nx
    std::vector<std::vector<std::complex<double>>> D[3];  // 6 x 6
    double a_variation = 0;        // max over the samples of max|A(t) - A(0)| / max|A(0)| (0: A is constant)
    // largest coefficient of B, C, D beyond kMaxHarmonic (those the n_azimuth samples resolve: up to n_azimuth / 2)
    // relative to the largest kept one, the q', q'' blocks weighted by omega, omega^2. Higher harmonics would fold onto
    // the kept ones undetected; the linearised coefficients have none above 2/rev (1/rev frame rotations, at most
    // two of them in D), which this checks up to n_azimuth / 2.
    double harmonic_remainder = 0;
    long realizations = 0;         // System realizations used
};

class PropellerSimulation {
public:
    PropellerSimulation(const PropellerDefinition& prop, const SimSettings& settings);
    ~PropellerSimulation();
    PropellerSimulation(const PropellerSimulation&) = delete;
    PropellerSimulation& operator=(const PropellerSimulation&) = delete;

    const SimSettings& settings() const;
    // polar inertia (kg m^2, about x_P) of the simulated blades, all N (the rigid-body part of the blade model)
    double bladesPolarInertia() const;
    const PropellerDefinition& propeller() const;

    // Equilibrium in the rotating frame, by Newton (SUNDIALS KINSOL) on the modal accelerations; with
    // Inflow::Momentum together with the strips' induced velocities (alternating fixed-point iterations).
    // Solved once per object, on the first call of this or of simulate(), linearize(), calcFrozenStaticLoads()
    // (thread-safe), and never changed afterwards: every call returns that one steady state.
    SteadyState solveSteady() const;
    // Time history from the steady state under prescribed hub motion, loads sampled
    // every dt_out (solves the steady state on first use). Thread-safe: several simulate() calls may run
    // concurrently on one object, with each other and with solveSteady().
    // Samples at t_first + i dt_out <= t_end (t_first = dt_out / 2 keeps samples off the pulse edges, where the
    // raised cosine's acceleration jumps: the midpoint rule then integrates the DFT exactly across them).
    // stats: if given, the integrator's work is written there.
    std::vector<HubLoadSample> simulate(const HubMotion& motion, double t_end, double dt_out, double t_first = 0.0,
                                        SimulationStats* stats = nullptr) const;

    // Hub loads (as in simulate) with the hub held at the static displacement q (no hub rates), the blade
    // states frozen at the steady state, averaged over one blade passage (n_azimuth instants): the
    // quasi-static hub loads of a rigid-blade rotor (elastic blades: the instantaneous loads with the modal
    // coordinates frozen, which is not a quasi-static state of theirs).
    std::array<double, 6> calcFrozenStaticLoads(const std::array<double, 6>& q, int n_azimuth = 16) const;

    // The linearisation about the steady state (see PeriodicLinearization), n_azimuth >= 2 kMaxHarmonic + 3 samples
    // per revolution (solves the steady state on first use). Rigid, modal (with or without lag states) and chain blades.
    PeriodicLinearization linearize(int n_azimuth = 8) const;

private:
    struct Steady;
    const Steady& steady() const;  // the steady state, solved on first use (thread-safe), immutable afterwards
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace whirl::sim

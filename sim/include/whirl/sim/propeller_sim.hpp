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
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "whirl/sim/reference_description.hpp"

namespace whirl::sim {

// rigid: 0 modes; modal: n_modes of the rotating FE; chain: n_segments rigid segments on Gimbal joints
// (whirl/sim/chain_blade.hpp), fully two-way coupled
enum class BladeModel { Rigid, Modal, Chain };
const char* toString(BladeModel b);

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

// Axial inflow at the blade strips (an option beyond the thesis, off by default).
//   None:     the thesis' strip model (§3.1.1): the strips see flight speed + rotation + blade motion only,
//             no induced velocity.
//   Momentum: annulus blade-element momentum theory (BEM) at the steady operating point. Each strip i
//             (radius r_i, width dr_i) sweeps an annulus whose induced axial velocity v_i satisfies
//               N * (axial force of strip i) = dT_i(v_i) = 4 pi r_i rho (V + v_i) v_i dr_i
//             (annulusMomentumThrust in aero.hpp): no swirl (a' = 0), no tip loss (as the thesis'
//             no-tip-loss choice), the strip force from the strip aerodynamics itself (deformed modal
//             blade included; r_i and dr_i of the undeformed strip). Windmilling (negative thrust) gives
//             v_i < 0; in the turbulent-wake state a = v_i / V < -0.4 Glauert's empirical correction
//             (Buhl's form) replaces the momentum relation (below a = -1, reversed flow at the disc, no
//             momentum model holds and the correction is merely extrapolated). Each strip's v_i is found
//             by a bracketed root search (Illinois false position); modal blades alternate it with the
//             Newton solve of the modal equilibrium until both converge.
//             Frozen-wake, quasi-steady inflow: the steady v_i is then kept fixed per strip, in the rotating
//             blade frame (along the rotor axis -x of the hub, moving with the disc), in simulate() and
//             calcFrozenStaticLoads(); the axial inflow each strip sees becomes V + v_i. A dynamic-inflow
//             model is beyond scope. Rigid and modal blades; chain blades throw whirl::Error.
enum class Inflow { None, Momentum };
const char* toString(Inflow i);         // "none" | "momentum"
Inflow parseInflow(const std::string& s);  // throws InputError (key --inflow)

// How simulate() steps its RK-Merson integrator (numerics only: the loads agree within the accuracy;
// tests/test_tm_regression.cpp holds the TMs of both to 1e-4).
//   Free:   steps as long as the error control allows, stopping exactly at the breaks of the hub motion
//           (HubMotion::breaks); the loads at the output times from the integrator's interpolated states.
//   Capped: the step capped at the output interval and a stop at every output time (Whirl's integration
//           before the free stepping; several times slower, kept for the benchmarks' comparison).
//   Bdf:    instead of RK-Merson, SUNDIALS CVODE's BDF method (variable order 1-5, Newton) on the free blade
//           states (the hub motion is prescribed): the modal coordinates and lag states, or the chain blades' joint
//           angles and speeds, these scaled as (y - y_steady) / eta_unit; relative and absolute tolerance = accuracy
//           on the scaled states, exact stops at the breaks, the loads at the output times from CVODE's
//           interpolant. The blades being independent, the Jacobian is block diagonal, one block per blade, by
//           forward differences of one column of every block at once (one right-hand side per blade state), and
//           the Newton matrix is factorized block by block. Implicit: its step is not limited by the stability of
//           the highest blade mode. Rigid, modal and chain blades (chain blades: not faster than free steps, see
//           README "Performance").
enum class StepPolicy { Free, Capped, Bdf };
const char* toString(StepPolicy p);         // "free" | "capped" | "bdf"
StepPolicy parseStepPolicy(const std::string& s);  // throws InputError (key --step)

struct SimSettings {
    BladeModel blades = BladeModel::Modal;
    int n_modes = 3;            // modal blades
    int n_segments = 12;        // chain blades (SPEC §9: N = 12 converged to ~0.1 % in frequency)
    double v = 0.0;             // flight speed (m/s)
    double rho = 1.255;         // air density (kg/m^3); 0 = vacuum
    double pitch_075 = 0.0;     // blade angle at 0.75 R (rad)
    double accuracy = 1e-6;     // RK-Merson accuracy (Simbody: relative above 1, absolute below); with
                                // eta_unit = 1e-6 the pulse-response loads are accurate to ~1e-5
    double eta_unit = 1e-6;     // modal states are integrated as (eta - eta_steady) / eta_unit
    bool unsteady_lift = false; // Jones' two-state Wagner lift lag per strip (off: the thesis' quasi-steady strips)
    double alpha_unit = 1e-6;   // lag states are integrated as (a - alpha_steady) / alpha_unit (rad)
    int threads = 0;            // simulate(): blade groups integrated in parallel threads (0 = all cores, 1 = one
                                // System with all blades; the results do not depend on it beyond round-off)
    Inflow inflow = Inflow::None;  // axial induced velocity (see Inflow); None = the thesis' model
    StepPolicy step = StepPolicy::Free;  // integrator stepping (see StepPolicy)
    // every field, once (whirl/fields.hpp: the generated keys); v and pitch_075 are each point's own
    template <class Self, class V>
    static void fields(Self& s, V&& v) {
        using fields::Role;
        v("blades", s.blades, Role::Input); v("n_modes", s.n_modes, Role::Input); v("n_segments", s.n_segments, Role::Input);
        v("v", s.v, Role::PerPoint); v("rho", s.rho, Role::Input); v("pitch_075", s.pitch_075, Role::PerPoint);
        v("accuracy", s.accuracy, Role::Input); v("eta_unit", s.eta_unit, Role::Input);
        v("unsteady_lift", s.unsteady_lift, Role::Input); v("alpha_unit", s.alpha_unit, Role::Input);
        v("threads", s.threads, Role::Execution); v("inflow", s.inflow, Role::Input); v("step", s.step, Role::Input);
    }
};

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

// Newton solve of F(x) = 0 with SUNDIALS KINSOL (dense, line search). Converged means max_i |F_i(x)| <= ftol,
// checked on the returned x whatever KINSOL's flag (KIN_STEP_LT_STPTOL alone is not convergence: the step
// stalled). Throws whirl::Error naming `what`, the flag and the residual otherwise.
struct NonlinearResult {
    std::vector<double> x;
    int iterations = 0;
    double residual = 0;      // max_i |F_i(x)| at the returned x
    int flag = 0;             // KINSOL's return flag (0 success, 1 initial guess ok, 2 step below tolerance)
};
NonlinearResult solveNonlinear(const std::function<void(const std::vector<double>&, std::vector<double>&)>& f,
                               std::vector<double> x0, double ftol, const std::string& what);

}  // namespace whirl::sim

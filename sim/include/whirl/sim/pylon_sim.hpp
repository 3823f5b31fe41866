// Time-domain 2-DOF whirl-flutter pylon (SPEC §4, §8 rung 7; thesis Table 3.1, Fig. 3.1, §2.3.1):
// the Simbody propeller on a pylon whose pitch and yaw about a pivot behind the hub are FREE, i.e.
// the coupled propeller-structure system integrated in time, the reference that the frequency-domain
// TM flutter solution must reproduce (thesis Fig. 2.7). Plain interface: no SimTK or Eigen types here.
//
// Model (sim/src/pylon_sim.cpp):
//   Ground --Universal at the pivot (a on -x_P behind the hub centre): q = [theta about y_P, psi about
//   the new z]--> pylon body (MobilityLinearSprings K_theta, K_psi; optional MobilityLinearDampers)
//   pylon --Pin about x_P at the hub centre (prescribed spin, the rotation sense of the model)--> hub
//   --> blades (rigid: welded bodies with BladeForce strips; chain: Gimbal chains, fully coupled).
// With P's axes a pitch theta moves the hub by z = -a theta, a yaw psi by y = +a psi (SPEC §4).
// No gravity. The air moves at -V x_P in Ground (= P at rest, origin at the undeflected hub centre).
// Inertia: PylonDefinition::i_theta / i_psi are the totals about the pivot INCLUDING the propeller (the
// structure carries it, thesis Table 3.1). The pylon body gets the totals minus the propeller's part
// about the pivot (m a^2 + transverse inertia, summed from the Simbody bodies of the undeformed
// propeller) and minus the transverse inertia I_p,add/2 of the added rotating inertia, which is a thin
// disc (polar I_p,add) spinning with the hub. So the totals equal Table 3.1, and I_p,add acts only
// through its gyroscopic moment, as the extra gyroscopic matrix of the frequency-domain equation.
// Rotation: the model's minus_x propeller is simulated directly; plus_x as its mirror image through
// the x-y plane of P (as PropellerSimulation, propeller_sim.hpp): theta and its rate are mirrored on input and output.
// Blades: Rigid (quasi-steady or unsteady-lift strips) or Chain; Modal is rejected (the modal blade
// needs a prescribed hub, see propeller_assembly.hpp).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "whirl/sim/reference_description.hpp"
#include "whirl/sim/modal_fit.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// thesis Table 3.1 (SPEC §4)
struct PylonDefinition {
    double pivot_distance = 0.85;            // a (m): the pivot lies a behind the hub centre on -x_P
    double k_theta = 1.37e5, k_psi = 1.66e5; // N m/rad
    double i_theta = 34.82, i_psi = 34.82;   // kg m^2 about the pivot, INCLUDING the propeller's mass
    double added_polar_inertia = 3.093;      // I_p,add (kg m^2): rotating inertia not in the propeller model
    double damping_theta = 0, damping_psi = 0;  // N m s/rad, viscous, on the pivot rotations
};

// Initial perturbation from the steady state (rad, rad/s).
struct PylonInitial {
    double theta = 1e-3, psi = 0.0, theta_dot = 0.0, psi_dot = 0.0;
};

struct PylonSample {
    double t = 0;
    double theta = 0, psi = 0, theta_dot = 0, psi_dot = 0;  // rad, rad/s
    std::array<double, 6> load{};  // loads by the propeller on the pylon, about the hub centre, in the
                                   // pylon's axes (P deflected), [Fx..Mz] (only with hub_loads)
};

struct PylonHistory {
    std::vector<PylonSample> samples;
    long steps = 0;        // integrator steps
    double wall_s = 0;     // wall time of the integration
};

// Mass properties as modelled (Simbody bodies of the undeformed propeller at the settings' pitch).
struct PylonMassProperties {
    double propeller_mass = 0;        // kg: blades + hub of the propeller definition (no I_p,add)
    double propeller_polar = 0;       // kg m^2 about x_P, hub centre
    double propeller_transverse = 0;  // kg m^2 about y_P (= z_P), hub centre
    double propeller_pivot_theta = 0, propeller_pivot_psi = 0;  // about the pivot (y_P, z_P axes)
    double disc_transverse = 0;       // I_p,add / 2
    double disc_mass = 0;             // kg, token mass of the disc at the hub centre (Simbody needs one)
    double pylon_theta = 0, pylon_psi = 0;  // the pylon body's own inertia about the pivot
};

class PylonSimulation {
public:
    // settings: blades (Rigid or Chain), v, rho, pitch_075 (the caller trims), accuracy (RK-Merson; the
    // pylon angles are ~1e-3 rad and Simbody's accuracy is absolute below 1: use <= 1e-8), n_segments,
    // unsteady_lift (rigid blades only).
    PylonSimulation(const PropellerDefinition& prop, const SimSettings& settings, const PylonDefinition& pylon);
    ~PylonSimulation();
    PylonSimulation(const PylonSimulation&) = delete;
    PylonSimulation& operator=(const PylonSimulation&) = delete;

    const SteadyState& steady() const;  // the propeller's steady state with the hub at rest (the start)
    const PylonMassProperties& massProperties() const;
    const PylonDefinition& pylon() const;
    const SimSettings& settings() const;

    // Free response from the steady state perturbed by `init`, sampled at t = i dt_out <= t_end (the
    // integrator steps exactly to each sample, largest step dt_out). Thread-safe (own System per call).
    PylonHistory simulate(const PylonInitial& init, double t_end, double dt_out, bool hub_loads = false) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The whirl modes of a pylon response: fitDampedModes on theta and psi jointly; of the oscillatory modes
// inside the low-pass' pass band, the largest (amplitude norm over theta, psi) of each whirl direction
// (from the hub orbit: backward against the propeller rotation, forward with it).
struct WhirlMode {
    double f_hz = 0, zeta = 0, sigma = 0, omega = 0;
    double amp_theta = 0, amp_psi = 0;  // rad
    int direction = 0;  // +1 forward (the hub orbits with the propeller rotation), -1 backward
};
struct WhirlFit {
    std::vector<WhirlMode> whirl;  // backward and forward whirl, increasing frequency (fewer if not found)
    ModalFitResult fit;            // every fitted mode
};
// Default fit settings for pylon responses: low-pass 40 Hz pass / 100 Hz stop band (rejects the blade
// passage N Omega = 134 Hz and above), decimation to <= 250 Hz, automatic order.
ModalFitSettings pylonFitSettings(double dt_out);
WhirlFit fitWhirlModes(const PylonHistory& h, RotationSense sense, double pivot_distance, const ModalFitSettings& s);

}  // namespace whirl::sim

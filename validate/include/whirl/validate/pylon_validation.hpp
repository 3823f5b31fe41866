// Time-domain validation of the TM flutter solution on the 2-DOF pylon (issue 6; SPEC §8 rung 7; the
// thesis' time-domain reference, Fig. 2.7): per airspeed
//   frequency domain: trim -> identify the propeller's TM (prescribed hub, pulses) -> remove the
//     propeller's rigid mass (Eq. 4.2-4.3, the mass properties of the simulated bodies) -> add I_p,add as
//     a gyroscopic matrix -> 2-DOF pylon (thesis Table 3.1, Phi_hub of SPEC §4) -> g-method / p-k;
//   time domain: the same propeller on the pylon with FREE pitch/yaw (whirl/sim/pylon_sim.hpp), released
//     from the steady state with a small perturbation -> matrix-pencil fit of the whirl modes;
// then frequency and damping ratio of the backward and forward whirl modes side by side, and the flutter
// speeds of both (zero crossing of the damping ratio, interpolated linearly between the speeds).
// Links sim/, identify/ and flutter/ (the only library that does): frequency-domain types stay inside.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "whirl/identify/identify.hpp"
#include "whirl/propeller/description.hpp"
#include "whirl/sim/pylon_sim.hpp"

namespace whirl::validate {

struct PylonValidationSettings {
    sim::SimSettings sim;           // blades (rigid | chain), n_segments, rho, unsteady_lift, accuracy of the TM
                                    // identification; v and pitch_075 are set per speed
    double time_accuracy = 1e-9;    // RK-Merson accuracy of the free pylon runs (angles ~1e-3 rad)
    std::string trim = "windmill";  // trim law per speed (sim/trim.hpp); empty: fixed pitch_075
    double pitch_075 = 0;           // rad, with an empty trim law
    // TM identification: thesis Table 3.3 (30 Hz band, 5e-4 amplitude, 402 samples per pulse width, 50 widths).
    // 402, not the library's default 50: the sampled DFT ratio of the raised cosine errs by ~(omega dt)^2 / 24
    // (identify.hpp), 1.3e-4 at the forward whirl (13 Hz) with 50, which moves that root by 1.4e-4.
    identify::PulseSettings pulse = [] {
        identify::PulseSettings p;
        p.samples_per_width = 402;
        return p;
    }();
    sim::PylonInitial initial;      // perturbation of the free runs
    double t_end = 3.0;             // s, free-run length
    double dt_out = 1e-3;           // s, sampling of the free runs (low-passed and decimated for the fit)
    bool method_pk = false;         // frequency domain: p-k instead of the g-method
    // frequency domain: steady-load term of the hub-fixed TM (conventions.hpp; docs/steady-loads.md): the
    // generalised force of the trim's steady torque on the pylon's gimbal axes. gimbal_pitch_yaw is the
    // time-domain pylon's own kinematics (pitch about y, then yaw about the pitched z); "none" = the thesis'
    // method (hub-fixed loads only), which misses it under shaft torque
    std::string steady_loads = "gimbal_pitch_yaw";
    int threads = 0;                // speeds and their identification runs in parallel (0: all cores); results do not depend on it
};

struct ModeComparison {
    int direction = 0;                  // -1 backward whirl, +1 forward (hub orbit vs propeller rotation)
    double f_td = 0, zeta_td = 0;       // time domain (Hz, damping ratio -sigma/|s|)
    double f_fd = 0, zeta_fd = 0;       // frequency domain (TM)
    // frequency domain without the steady-load term (the thesis' method; NaN when steady_loads is "none")
    double f_fd_hub_fixed = 0, zeta_fd_hub_fixed = 0;
};

struct PylonValidationPoint {
    double v = 0, pitch_075 = 0;        // m/s, rad
    std::vector<ModeComparison> modes;  // backward, forward
    double fit_residual = 0;            // relative rms of the matrix-pencil fit
    long td_steps = 0;
    double td_wall_s = 0, tm_wall_s = 0;  // free run + fit; trim + TM identification
    sim::PylonMassProperties mass;      // as modelled at this pitch (removed from the TM)
};

struct PylonValidationResult {
    std::vector<PylonValidationPoint> points;  // in the order of the speeds
    // flutter speeds: the lowest onset (damping ratio from > 0 to <= 0 with increasing V) over both modes,
    // linear interpolation between the given speeds (NaN: none in the range)
    double vf_time = 0, vf_frequency = 0;
    int direction_time = 0, direction_frequency = 0;  // whirl mode that goes unstable
    double f_flutter_time = 0, f_flutter_frequency = 0;
    // the flutter solver's own onset on the TMs interpolated linearly in V between the speeds (NaN: none)
    double vf_solver = 0, f_flutter_solver = 0;
};

// The flutter-speed part of the acceptance: what was compared and whether it passed. Both domains with an
// onset: compared, passed when |vf_time - vf_frequency| <= tolerance vf_frequency. An onset in one domain only:
// failed. Neither with an onset: not compared (`text` says so, and whether both are stable at every speed or
// unstable from some speed on), passed when the two domains agree on the stability (damping ratio > 0 or <= 0)
// of every mode at every speed; failed when they differ or a whirl mode was not found (NaN).
struct FlutterSpeedCheck {
    bool compared = false;  // both onsets found (otherwise the flutter speed is not compared)
    bool passed = false;
    double rel_difference = 0;  // |vf_time - vf_frequency| / vf_frequency when compared (NaN otherwise)
    std::string text;           // e.g. "time domain 141.20 m/s, TM 140.90 m/s (0.21 %)"
};
FlutterSpeedCheck checkFlutterSpeeds(const PylonValidationResult& r, double tolerance);

// Speeds strictly increasing. progress(done, total) after each speed (any thread; may be empty).
PylonValidationResult validatePylon(const propeller::PropellerDefinition& prop, const sim::PylonDefinition& pylon,
                                    const std::vector<double>& speeds, const PylonValidationSettings& s,
                                    const std::function<void(std::size_t, std::size_t)>& progress = {});

// The frequency-domain half alone: the whirl modes of the pylon with the identified TMs `tms` (one per
// speed, in increasing V, same frequency grid), their rigid mass `mass` (one per speed) removed and
// I_p,add added as a gyroscopic matrix, the steady-load term of `steady_loads` from each TM's steady hub
// moment (PointTM::steady.load[3]). modes[iv] = {backward, forward} as ModeComparison with only the
// *_fd fields set; vf/f_flutter: the solver's refined onset (NaN: none).
struct FrequencyDomainResult {
    std::vector<std::vector<ModeComparison>> modes;
    double vf_solver = 0, f_flutter_solver = 0;
};
FrequencyDomainResult pylonFrequencyDomain(const propeller::PropellerDefinition& prop, const sim::PylonDefinition& pylon,
                                           const std::vector<identify::PointTM>& tms,
                                           const std::vector<sim::PylonMassProperties>& mass, bool method_pk = false,
                                           const std::string& steady_loads = "gimbal_pitch_yaw");

// The lowest onset (zeta > 0 -> <= 0) over the modes, linear in V between the points.
void interpolateOnset(const std::vector<double>& v, const std::vector<std::vector<double>>& zeta_per_mode,
                      const std::vector<std::vector<double>>& f_per_mode, double& vf, double& ff, int& mode);

}  // namespace whirl::validate

// Trim of the constant-speed propeller by collective pitch (thesis §3.1.3, SPEC §4):
//   windmill: shaft torque = 0;
//   power:    P = P_max, ramped linearly from ramp_fraction * P_max at ramp_v0 to P_max at ramp_v1;
//   tq:       constant thrust / dynamic pressure T/q.
// Each evaluation solves the steady state (blade equilibrium in the rotating frame, KINSOL) at a pitch;
// the pitch is found by a bracketed root search (Illinois false position).
#pragma once

#include <string>
#include <vector>

#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

enum class TrimLaw { Windmill, Power, ThrustOverQ };
TrimLaw parseTrimLaw(const std::string& s);  // "windmill" | "power" | "tq"; throws InputError
const char* toString(TrimLaw t);


// Stability of the isolated blade at a steady state (modal and chain blades; from SteadyState::blade_state_matrix):
// the eigenvalue with the largest real part of the hub-held blade with quasi-steady strips. A positive real
// part is an instability of the blade alone, independent of any whirl: "flutter" (complex pair) or
// "divergence" (real root).
struct BladeStability {
    bool computed = false;     // false: rigid blades (no state matrix)
    bool stable = true;
    std::string kind;          // "stable" | "flutter" | "divergence" | "not computed"
    double max_real_1_s = 0;   // 1/s, largest real part
    double freq_hz = 0;        // |Im| / 2 pi of that root
    double damping_ratio = 0;  // -Re / |lambda| of that root
};
BladeStability bladeAloneStability(const SteadyState& s);

struct TrimPoint {
    double v = 0;
    TrimLaw law = TrimLaw::Windmill;
    double target = 0;       // torque (N m), power (W) or thrust (N) aimed at
    double pitch_075 = 0;    // rad
    SteadyState steady;
    double ct = 0, cp = 0, j = 0, efficiency = 0;  // C_T = T/(rho n^2 D^4), C_P = P/(rho n^3 D^5), J = V/(n D), T V / P
    int evaluations = 0;     // steady-state solves used by the pitch search
    bool converged = true;   // the pitch search met its tolerance (bracket 1e-12 rad, residual not above the ends')
    double residual = 0;     // residual of the law at the returned pitch (N m, W or N)
    std::string message;     // why not converged
    BladeStability blade;    // the isolated blade at this trim (modal blades)
};

// Target of the law at speed v (for the power law with its ramp).
double trimTarget(TrimLaw law, const OperatingDefinition& op, double v, double rho);

// Trim at speed v; `base` gives the blade model, density and accuracies (its pitch is the first guess
// when non-zero). Throws whirl::Error naming the law, the speed and the reachable range when the target cannot
// be reached, and naming the pitch when a steady state on the way fails. A pitch search that ends without
// convergence returns converged = false (reported by `whirl trim`; trimmedPitch refuses it).
TrimPoint trimPropeller(const PropellerDefinition& prop, const SimSettings& base, TrimLaw law,
                        const OperatingDefinition& op, double v);

// The pitch of a trim for a computation that uses it (identification, validation): tp.pitch_075 when the pitch
// search converged, else whirl::Error naming the law, the speed and the reason. A trim that did not converge is
// never used: its pitch is not a trim. (A steady state that fails during the pitch search is already an error of
// trimPropeller.)
double trimmedPitch(const TrimPoint& tp);

// Steady state at a given pitch (no trim), with the coefficients filled.
TrimPoint steadyAtPitch(const PropellerDefinition& prop, const SimSettings& base, double v, double pitch_075);

}  // namespace whirl::sim

// Airframe aerodynamics in the flutter equation and the built-in Theodorsen typical section.
#pragma once

#include "whirl/flutter/types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace whirl::flutter {

// Theodorsen's function C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k)) for harmonic motion e^{i omega t},
// k = omega b / U >= 0 (C(0) = 1). For k < 0 it returns conj(C(-k)).
cdouble theodorsenC(double k);

// Generalised aerodynamic forces of the airframe: F_aero = q_inf * Q(k) * q, with k = omega b / V,
// q_inf = rho V^2 / 2. Q(k) is n x n complex for harmonic motion e^{i omega t} and is called with k >= 0.
// dQdk is optional; without it the g-method differentiates Q numerically.
struct AirframeAero {
    double ref_length = 0.0;  // b [m] (reference length of k; for a section: the semichord)
    double rho = 0.0;         // air density [kg/m^3]
    std::function<MatXc(double k)> Q;
    std::function<MatXc(double k)> dQdk;
    // The lowest reduced frequency of Q's data (a table starting above k = 0); the static (k = 0) stiffness of
    // the flutter equation takes Q there when the table has no k = 0 entry.
    double k_min = 0.0;
};

// Theodorsen typical section, plunge h (positive DOWN, m) and pitch alpha (nose up, rad) about the
// elastic axis at a*b aft of mid-chord (Theodorsen 1935, NACA Rep. 496; Bisplinghoff-Ashley-Halfman
// §5-6; Hodges & Pierce §5.5), per unit span times `span`:
//   -L  = generalised force of h,  M_alpha = generalised force of alpha,
//   L   = pi rho b^2 (h'' + U a' - b a alpha'') + 2 pi rho U b C(k) (h' + U alpha + b (1/2 - a) alpha')
//   M_a = pi rho b^2 (b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'')
//         + 2 pi rho U b^2 (a + 1/2) C(k) (h' + U alpha + b (1/2 - a) alpha')
// Returns Q(k) (2x2, DOF order [h, alpha]) such that [-L, M_a] = q_inf Q(k) [h, alpha].
MatXc typicalSectionQ(double k, double b, double a, double span = 1.0);

// AirframeAero for a typical section whose modal coordinates are (h, alpha) themselves, or, when
// `modes` (2 x n: rows h, alpha at the section) is given, Q_gen = modes^T Q modes.
AirframeAero typicalSectionAero(double b, double a, double rho, double span = 1.0, MatXd modes = MatXd());

// Tabulated generalised aerodynamic forces Q(k_i) (n x n, harmonic e^{i omega t}) at increasing reduced
// frequencies k_i >= 0: natural cubic spline per element in k (linear for 2 points), with the spline's
// exact derivative as dQdk; k outside [k_0, k_last] is a whirl::Error naming `label`.
AirframeAero tabulatedAero(std::vector<double> k, std::vector<MatXc> Q, double ref_length, double rho,
                           std::string label = "airframe Q(k) table");

// Built-in strip model of lifting surfaces: each strip is a Theodorsen typical section (typicalSectionQ)
// of width `span`, semichord b and elastic axis at a*b aft of mid-chord, moving with the modal plunge h
// (m per unit modal coordinate, positive down) and pitch alpha (rad, nose up) at the strip; the strip's
// own reduced frequency is k b / ref_length. Q(k) = sum_s P_s^T Q_s P_s, P_s = [h; alpha] (2 x n).
struct TheodorsenStrip {
    double span = 0.0, b = 0.0, a = 0.0;
    VecXd plunge, pitch;  // n values each
    double factor = 1.0;  // on the strip's forces: the slipstream factor w_kk inside a propeller's slipstream, else 1
};
AirframeAero theodorsenStripAero(std::vector<TheodorsenStrip> strips, double ref_length, double rho);

}  // namespace whirl::flutter

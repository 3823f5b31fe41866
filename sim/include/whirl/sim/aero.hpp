// Strip-theory aerodynamics of one blade strip (thesis §3.1.1): lift slope cl_alpha, |C_L| <= cl_max,
// constant drag cd_min, no aerodynamic moment, no induced velocity (the optional momentum inflow of
// SimSettings::inflow enters through the relative wind w; see annulusMomentumThrust). Plain types;
// frame-agnostic: every vector is given in one common frame.
#pragma once

#include "whirl/sim/reference_description.hpp"

namespace whirl::sim {

struct StripForce {
    double alpha = 0;     // angle of attack (rad): angle of the relative wind below the chord line
    double cl = 0, cd = 0;
    double q = 0;         // dynamic pressure of the in-plane relative wind (Pa)
    bool at_cl_max = false;
    Vec3 force{0, 0, 0};  // on the blade, in the frame of the input vectors (N)
};

// w: velocity of the air relative to the strip point; s1 (spanwise), s2 (chordwise to the leading edge),
// s3 = s1 x s2: the strip's section axes; all in one frame. The spanwise component of w is ignored.
// cl_offset: an additional lift coefficient (e.g. from an unsteady lift model), 0 for quasi-steady.
// alpha_lift: when given, the angle of attack used for C_L (e.g. the effective angle of an unsteady lift
// model); the force directions still follow the instantaneous relative wind.
StripForce calcStripForce(const AeroDefinition& aero, double rho, double chord, double width, const Vec3& w,
                          const Vec3& s1, const Vec3& s2, const Vec3& s3, const double* alpha_lift = nullptr);

// Axial momentum theory of one annulus (radius r, width dr) of the rotor disc, no swirl, no tip loss: the
// thrust (N, along the flight direction, all blades) that the annulus must carry for an induced axial
// velocity vi (m/s, positive along the inflow, i.e. the axial inflow at the disc is V + vi) at flight speed
// V >= 0:
//   propeller and light windmill states (a = vi / V >= -0.4):  dT = 4 pi r rho (V + vi) vi dr
//   turbulent-wake state (a < -0.4, windmill/turbine side, where the momentum relation fails):
//     Glauert's empirical correction in Buhl's form (NREL/TP-500-36834, 2005, with F = 1),
//     C_T = 8/9 - 4/9 a_t + 14/9 a_t^2 with a_t = -a and dT = -C_T (1/2) rho V^2 2 pi r dr,
//     which joins the momentum branch with equal value and slope at a = -0.4.
// dT is continuous and strictly increasing in vi over the whole real line (-> -inf / +inf).
double annulusMomentumThrust(double rho, double V, double vi, double r, double dr);
constexpr double kTurbulentWakeInduction = -0.4;  // a = vi / V below which the empirical correction is used

// Unsteady (circulatory) lift by R.T. Jones' two-state approximation of the Wagner function
// phi(s) = 1 - A1 exp(-b1 s) - A2 exp(-b2 s), s = W t / b (b = half chord), SPEC §6:
//   a_i' = -(b_i W / b) a_i + (b_i W / b) alpha_qs      (lag angles a_i, rad)
//   alpha_eff = (1 - A1 - A2) alpha_qs + A1 a1 + A2 a2
// In steady flow a_i = alpha_qs and alpha_eff = alpha_qs. Its frequency response is
// C_J(k) = 1 - A1 i k / (i k + b1) - A2 i k / (i k + b2), an approximation of Theodorsen's C(k).
struct JonesWagner {
    static constexpr double A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3;
    static double effectiveAlpha(double alpha_qs, const double a[2]) { return (1 - A1 - A2) * alpha_qs + A1 * a[0] + A2 * a[1]; }
    static void derivatives(double alpha_qs, double W, double semichord, const double a[2], double adot[2]) {
        const double r = W / semichord;
        adot[0] = b1 * r * (alpha_qs - a[0]);
        adot[1] = b2 * r * (alpha_qs - a[1]);
    }
};

}  // namespace whirl::sim

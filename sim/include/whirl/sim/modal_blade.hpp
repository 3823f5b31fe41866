// A blade reduced to n real modes of the rotating Timoshenko FE (n = 0: rigid), prepared for the
// multibody model: plain arrays only, so the Simbody translation units can use it (SPEC §9).
//
// Elastic displacement of a section point s at radius x: delta_p = sum_k psi_k(x, s) eta_k with
// psi_k = u_k(x) + theta_k(x) x s (B frame). With the blade root frame B moving with angular velocity w,
// angular acceleration a_w and origin acceleration a_0, the modal equations are (first order in eta)
//   eta'' + (G + D) eta' + K eta = -S_k . a_0 - tr(B^T Q_k) + f_aero,k,   B = [a_w]x + [w]x^2
// where K = diag(omega_k^2) holds the elastic, geometric (centrifugal tension), spin-softening and
// propeller-moment stiffness at the operating Omega (computed once by the FE), G the Coriolis matrix at
// Omega. S_k = int rho psi_k dV and Q_k = int rho psi_k p0^T dV (p0 = undeformed position) are the modal
// inertia integrals that also give the elastic part of the root loads.
#pragma once

#include <vector>

#include "whirl/sim/blade_mesh.hpp"

namespace whirl::sim {

struct ModalBladeData {
    int n_modes = 0;
    double omega = 0;            // rad/s, the speed the modes were computed at
    double collective = 0;       // rad
    std::vector<double> omega_n;  // rad/s (rotating)
    std::vector<double> K, G, D;  // n x n row-major: stiffness diag(omega_n^2), Coriolis at omega, modal damping
    std::vector<Vec3> S;          // per mode, kg (B)
    std::vector<Mat3> Q;          // per mode, kg m (B)
    // rigid blade mass properties from the same discretisation, about the B origin (hub centre), in B
    double mass = 0;
    Vec3 first_moment{0, 0, 0};  // kg m
    Mat3 inertia{};              // kg m^2
    // aerodynamic strips: reference point (quarter chord) and section axes in B, and per mode the
    // displacement (u) and rotation (theta) of the strip's section at the pitch axis
    struct Strip {
        AeroStrip geom;
        Vec3 p0, s1, s2, s3;       // B
        Vec3 ac;                   // vector from the pitch axis to the quarter chord (B)
        std::vector<Vec3> u, th;   // per mode
    };
    std::vector<Strip> strips;
    // tip motion per mode in the tip section frame: flap (along s3), lag (along s2), torsion (about s1)
    std::vector<double> tip_flap, tip_lag, tip_torsion;
    Vec3 tip_s2{0, 1, 0}, tip_s3{0, 0, 1};
};

// Build the reduced blade at blade collective pitch `collective` (rad) and speed omega (rad/s).
ModalBladeData buildModalBlade(const BladeDefinition& blade, const AeroDefinition& aero, double collective,
                               double omega, int n_modes);

}  // namespace whirl::sim

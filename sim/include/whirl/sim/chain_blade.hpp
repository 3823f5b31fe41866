// The "chain" blade (SPEC §9, issue 3): each blade a chain of N rigid segments on Gimbal joints with
// torsion/flap/lag springs, built from the same reference description (section data, k_scale, m_scale)
// as the Timoshenko FE. Plain types only: the data are prepared with Eigen (chain_data.cpp) and used by
// the Simbody translation units (chain_blade.cpp, propeller_assembly.cpp), which must not share a translation
// unit with Eigen (SPEC §9).
//
// Discretisation (a choice of this project, documented here and tested in tests/test_chain_blade.cpp):
//  * N equal segments of length h = L / N between the radii r_i = r_root + i h; segment i is a rigid
//    body spanning [r_i, r_i+1] with the mass properties integrated exactly (Gauss-Legendre between the
//    stations) from the section mass data: mass, centre of mass, inertia incl. the section's own rotary
//    inertia, each section rotated by its own blade angle beta(r) = collective + twist(r).
//  * Joint i sits at the inboard end r_i of segment i (joint 0 at the blade root radius, on the hub).
//    Its body frame J_i is the section frame S at r_i (x = s1 radial along the pitch axis, y = s2
//    chordwise to the leading edge, z = s3 normal): R_BJ = rotation about e1 by -beta(r_i). The Gimbal's
//    body-fixed x-y-z angles are then torsion (about s1), flap (about s2), lag (about s3).
//  * Joint stiffness "centred on the joint": joint i carries the flexibility of the blade between the
//    midpoints of the adjacent segments, [r_i - h/2, r_i + h/2] (root joint: [r_root, r_root + h/2]),
//        F_i = int R_JS(r) S_rot(r) R_JS(r)^T dr,   K_i = F_i^-1  (3x3, in J_i),
//    S_rot = the rotational 3x3 block of the section compliance C^-1 (moments -> twist/curvatures with
//    the section forces zero: shear and axial flexibility left out, SPEC §9). The rotation of segment i
//    then equals the beam's rotation at the segment's midpoint (midpoint rule on the curvature), so tip
//    deflections and frequencies converge as h^2 (a joint carrying its whole segment, [r_i, r_i+1],
//    would converge as h only). The outer half of the tip segment carries no flexibility (the bending
//    moment vanishes at the free tip).
//  * Structural damping: a modal damping matrix C = M Phi diag(2 zeta omega_k) Phi^T M on the joint
//    speeds, from the chain's own linearised mass and stiffness matrices (in vacuum, rotating at Omega,
//    about the undeformed chain; Phi mass-normalised). Every mode of the non-gyroscopic chain then gets
//    the blade's damping_ratio, as the FE/modal blade (beam_fe.hpp applies damping_ratio to each real
//    mode of K(Omega), M). It acts on relative joint rates only, so it is internal to the blade and valid
//    with free hub motion.
//  * Aerodynamic strips (aeroStrips of blade_mesh.hpp) are attached to the segment containing their radius;
//    their section axes are those of the strip's own blade angle, fixed in that segment. With
//    N = n_strips (12 and 12 by default) every strip sits at its segment's midpoint, whose rotation is the
//    beam's rotation there; N = 2 n_strips puts strips on segment boundaries (an O(h) twist error there).
//    Quasi-steady strips only: SimSettings::unsteady_lift is rejected for chain blades (not implemented).
// Measured on the reference blade (tests/test_chain_blade.cpp): first flap at Omega -1.6 / -0.18 / +0.16 %
// from the FE (25 elements) for N = 6 / 12 / 24 (ratio of successive differences 4.3: O(h^2)); static
// tip deflection under distributed aerodynamic load 1.6 % above the converged chain at N = 12; hub-load
// transfer functions below 30 Hz N = 12 vs 24 within 0.5 %. Cost: RK-Merson is stability-limited by the
// chain's stiffest modes (17.5 kHz for N = 12: steps ~2.2e-5 s at any accuracy from 1e-4 to 1e-8),
// ~15 s CPU per blade per simulated second on this machine (bench/bench_sim.cpp).
#pragma once

#include <array>
#include <vector>

#include "whirl/sim/blade_mesh.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

struct ChainBladeData {
    int n_segments = 0;
    double collective = 0;   // rad
    double root_radius = 0, tip_radius = 0;
    struct Segment {
        double r_in = 0, r_out = 0;  // m, radii of its inboard joint and of its outer end
        double beta = 0;             // blade angle at the joint (rad): orientation of the body frame J
        Mat3 K{};                    // joint stiffness in J (torsion, flap, lag), N m / rad
        double mass = 0;             // kg
        Vec3 com{0, 0, 0};           // m, centre of mass in J, from the joint
        Mat3 inertia{};              // kg m^2 about the joint point, in J
    };
    std::vector<Segment> segments;
    struct Strip {
        AeroStrip geom;
        int segment = 0;
        Vec3 p{0, 0, 0};             // quarter-chord point in the segment's frame J (m)
        Vec3 s1, s2, s3;             // the strip's section axes in J
    };
    std::vector<Strip> strips;
    Vec3 tip_point{0, 0, 0};         // blade tip on the pitch axis, in the last segment's frame
    double tip_beta = 0;             // blade angle at the tip (rad): tip section axes in B
    // modal damping matrix on the 3N joint speeds (row-major, N m s / rad); empty = undamped
    std::vector<double> damping;
    std::vector<double> omega_n;     // rad/s, natural frequencies of the linearised chain (vacuum, Omega)
};

// Geometry, mass properties, joint stiffness and strips (no damping yet: see prepareChainBlade).
ChainBladeData buildChainBlade(const BladeDefinition& blade, const AeroDefinition& aero, double collective,
                               int n_segments);

// Modal damping matrix C = M Phi diag(2 zeta omega) Phi^T M of the symmetric pair (K, M) (n x n,
// row-major), and the natural frequencies omega (rad/s). Throws if K, M is not positive definite.
std::vector<double> modalDampingMatrix(const std::vector<double>& M, const std::vector<double>& K, int n,
                                       double zeta, std::vector<double>& omega);

// The chain blade of a propeller at the settings' pitch and n_segments, with its damping matrix and the
// natural frequencies of the linearised chain (vacuum, spinning at the propeller's Omega): buildChainBlade
// plus the linearisation in Simbody (chain_blade.cpp).
ChainBladeData prepareChainBlade(const PropellerDefinition& prop, const SimSettings& set);

// Free vibration of one chain blade spinning at the propeller's Omega in the settings' flow (v, rho, pitch,
// n_segments, accuracy): the "pluck test". The blade is held at t < 0 in the static deflection under an
// added constant tip force `tip_force` (N, along the tip's undeformed flap direction s3) and released at
// t = 0; RK-Merson. Tip deflections as HubLoadSample::tip (relative to the undeformed blade).
struct TipHistory {
    std::vector<double> t;
    std::vector<std::array<double, 3>> tip;
    std::array<double, 3> steady{};  // tip deflection of the steady state without the tip force
    long steps = 0;                  // integrator steps taken
};
TipHistory chainFreeVibration(const PropellerDefinition& prop, const SimSettings& set, double tip_force, double t_end,
                              double dt_out);

}  // namespace whirl::sim

// Blade and propeller reference description (as read from a model file): stations, section properties and
// their linear interpolation, hub, aerodynamic and operating settings. Plain C++ types only (no Eigen, no
// Simbody) so that any translation unit may include this header. The discretisation of the blade for the
// simulation (beam elements, aerodynamic strips) is whirl_sim's (whirl/sim/blade_mesh.hpp).
//
// Frames (see whirl/conventions.hpp): section properties are given in the section frame S about the
// pitch axis; whirl/propeller/section_frame.hpp turns them into the blade frame B.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "whirl/conventions.hpp"
#include "whirl/fields.hpp"
#include "whirl/record.hpp"

namespace whirl::propeller {

using Mat3 = std::array<std::array<double, 3>, 3>;
using Mat6 = std::array<std::array<double, 6>, 6>;
using Vec3 = std::array<double, 3>;

// Mass of a section per unit length, about the pitch axis, in S: m, centre of mass (0, c2, c3) and the
// second-moment tensor Sigma = int rho s s^T dA about the pitch axis (Sigma_22 = int rho s2^2, ...).
struct SectionMass {
    double m = 0;           // kg/m
    Vec3 cg{0, 0, 0};       // m (cg[0] = 0)
    Mat3 sigma{};           // kg m (per unit length: kg m^2 / m)
};

// One station of the reference description (as in the file, SI).
struct Station {
    double r = 0;              // m, radius of the station on the pitch axis
    double chord = 0;          // m
    double twist = 0;          // rad, added to the collective pitch: beta(r) = theta_coll + twist(r)
    std::optional<double> thickness;  // t/c
    double pitch_axis = 0.25;  // chordwise position of the pitch axis, fraction of chord from the LE
    // Engineering section properties (present unless a full matrix was given).
    double EA = 0, EI_flap = 0, EI_lag = 0, GJ = 0, GA_flap = 0, GA_lag = 0;  // N, N m^2, N
    double mass = 0, i_flap = 0, i_lag = 0;                                   // kg/m, kg m
    double cg_chord = 0, cg_normal = 0, ea_chord = 0, ea_normal = 0, sc_chord = 0, sc_normal = 0;  // m
    bool full_stiffness = false, full_mass = false;
    Mat6 stiffness{};  // 6x6 in S about the pitch axis (strain order of conventions.hpp), unscaled
    Mat6 mass6{};      // 6x6 in S about the pitch axis, acting on [u; theta] velocities, unscaled
    int line = 0;      // line in the file
    // every field, once (whirl/fields.hpp: the generated keys)
    template <class Self, class V>
    static void fields(Self& s, V&& v) {
        using fields::Role;
        v("r", s.r, Role::Input); v("chord", s.chord, Role::Input); v("twist", s.twist, Role::Input);
        v("thickness", s.thickness, Role::Input); v("pitch_axis", s.pitch_axis, Role::Input);
        v("EA", s.EA, Role::Input); v("EI_flap", s.EI_flap, Role::Input); v("EI_lag", s.EI_lag, Role::Input);
        v("GJ", s.GJ, Role::Input); v("GA_flap", s.GA_flap, Role::Input); v("GA_lag", s.GA_lag, Role::Input);
        v("mass", s.mass, Role::Input); v("i_flap", s.i_flap, Role::Input); v("i_lag", s.i_lag, Role::Input);
        v("cg_chord", s.cg_chord, Role::Input); v("cg_normal", s.cg_normal, Role::Input);
        v("ea_chord", s.ea_chord, Role::Input); v("ea_normal", s.ea_normal, Role::Input);
        v("sc_chord", s.sc_chord, Role::Input); v("sc_normal", s.sc_normal, Role::Input);
        v("full_stiffness", s.full_stiffness, Role::Input); v("full_mass", s.full_mass, Role::Input);
        v("stiffness", s.stiffness, Role::Input); v("mass6", s.mass6, Role::Input);
        v("line", s.line, Role::Provenance);
    }
};

struct BladeDefinition {
    std::string source;          // file name
    std::vector<Station> stations;
    int n_elements = 25;         // Timoshenko elements (n_elements + 1 nodes), thesis §3.1.1
    double k_scale = 1.0;        // multiplies every section stiffness
    double m_scale = 1.0;        // multiplies every section mass property
    double damping_ratio = 0.005;  // structural modal damping ratio of every blade mode
    template <class Self, class V>
    static void fields(Self& s, V&& v) {  // every field, once (whirl/fields.hpp)
        using fields::Role;
        v("source", s.source, Role::Provenance); v("stations", s.stations, Role::Input);
        v("n_elements", s.n_elements, Role::Input); v("k_scale", s.k_scale, Role::Input); v("m_scale", s.m_scale, Role::Input);
        v("damping_ratio", s.damping_ratio, Role::Input);
    }

    double rootRadius() const { return stations.front().r; }
    double tipRadius() const { return stations.back().r; }
    double length() const { return tipRadius() - rootRadius(); }
    // Linear interpolation of the reference description at radius r (twist, chord, matrices).
    double chordAt(double r) const;
    double twistAt(double r) const;
    double pitchAxisAt(double r) const;
    Mat6 stiffnessAt(double r) const;  // scaled by k_scale, in S about the pitch axis
    SectionMass massAt(double r) const;  // scaled by m_scale, in S about the pitch axis
};

struct AeroDefinition {
    int n_strips = 12;
    double cl_alpha = 2 * kPi;  // 1/rad
    double cl_max = 1.5;
    double cd_min = 0.15;
    template <class Self, class V>
    static void fields(Self& s, V&& v) {  // every field, once (whirl/fields.hpp)
        using fields::Role;
        v("n_strips", s.n_strips, Role::Input); v("cl_alpha", s.cl_alpha, Role::Input); v("cl_max", s.cl_max, Role::Input);
        v("cd_min", s.cd_min, Role::Input);
    }
};

struct HubDefinition {
    double mass = 0;                // kg
    double polar_inertia = 0;       // kg m^2 about x_P
    double transverse_inertia = 0;  // kg m^2 about y_P, z_P
    template <class Self, class V>
    static void fields(Self& s, V&& v) {  // every field, once (whirl/fields.hpp)
        using fields::Role;
        v("mass", s.mass, Role::Input); v("polar_inertia", s.polar_inertia, Role::Input);
        v("transverse_inertia", s.transverse_inertia, Role::Input);
    }
};

// Operating conditions and trim-law parameters (SPEC §4, thesis §3.1.3).
struct OperatingDefinition {
    double v_dive = 142.0;          // m/s (thesis V_D)
    double rho = 1.255;             // kg/m^3
    double p_max = 500e3;           // W
    double ramp_fraction = 0.2;     // P at ramp_v0 = ramp_fraction * P_max
    double ramp_v0 = 0.2;           // x V_D
    double ramp_v1 = 0.35;          // x V_D
    double t_over_q = 0.2851;       // m^2
    template <class Self, class V>
    static void fields(Self& s, V&& v) {  // every field, once (whirl/fields.hpp)
        using fields::Role;
        v("v_dive", s.v_dive, Role::Input); v("rho", s.rho, Role::Input); v("p_max", s.p_max, Role::Input);
        v("ramp_fraction", s.ramp_fraction, Role::Input); v("ramp_v0", s.ramp_v0, Role::Input); v("ramp_v1", s.ramp_v1, Role::Input);
        v("t_over_q", s.t_over_q, Role::Input);
    }
};

struct PropellerDefinition {
    std::string source, name, description, text;  // text: the whole model file (provenance)
    int n_blades = 5;
    RotationSense rotation = RotationSense::MinusX;
    double omega = 0;               // rad/s
    double nominal_pitch_075 = 0;   // rad, blade angle at 0.75 R for modal analysis without a trim
    double extra_polar_inertia = 0; // I_p,add on the hub (kg m^2), off by default (SPEC §4)
    bool keep_polar_inertia = true; // m_scale keeps the propeller polar inertia (thesis §3.1.2)
    HubDefinition hub;
    BladeDefinition blade;
    AeroDefinition aero;
    OperatingDefinition operating;
    // every field, once (whirl/fields.hpp); the model text is an input too (what the file says beyond the parsed
    // fields: nothing, but a changed file is a changed model)
    template <class Self, class V>
    static void fields(Self& s, V&& v) {
        using fields::Role;
        v("source", s.source, Role::Provenance); v("name", s.name, Role::Provenance);
        v("description", s.description, Role::Provenance); v("text", s.text, Role::Input);
        v("n_blades", s.n_blades, Role::Input); v("rotation", s.rotation, Role::Input); v("omega", s.omega, Role::Input);
        v("nominal_pitch_075", s.nominal_pitch_075, Role::Input); v("extra_polar_inertia", s.extra_polar_inertia, Role::Input);
        v("keep_polar_inertia", s.keep_polar_inertia, Role::Input); v("hub", s.hub, Role::Input); v("blade", s.blade, Role::Input);
        v("aero", s.aero, Role::Input); v("operating", s.operating, Role::Input);
    }
    double tipRadius() const { return blade.tipRadius(); }
    // collective pitch that gives blade angle `pitch_075` at 0.75 R
    double collectiveFor(double pitch_075) const { return pitch_075 - blade.twistAt(0.75 * tipRadius()); }
};

}  // namespace whirl::propeller

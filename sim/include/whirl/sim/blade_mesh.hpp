// Discretisation of the blade's reference description (whirl/propeller/description.hpp) for the simulation:
// Timoshenko beam elements and aerodynamic strips. Kept separate from the reference description and logged by
// `whirl describe`. Plain C++ types only (no Eigen, no Simbody) so that any translation unit may include this header.
#pragma once

#include <vector>

#include "whirl/sim/reference_description.hpp"

namespace whirl::sim {

struct BeamElementData {
    double x1 = 0, x2 = 0;  // radial positions of the element's nodes (m, from the rotation axis)
    double beta = 0;        // blade angle at the element midpoint (collective + twist), rad
    Mat6 stiffness_B{};     // section stiffness at the midpoint, in B, about the pitch axis (scaled)
    SectionMass mass_B;     // section mass at the midpoint, in B, about the pitch axis (scaled)
};
struct BladeMesh {
    std::vector<double> node_r;             // n_elements + 1 node radii
    std::vector<double> node_beta;          // blade angle at each node (rad)
    std::vector<BeamElementData> elements;
};
BladeMesh discretiseBlade(const BladeDefinition& blade, double collective);

struct AeroStrip {
    double r = 0, width = 0, chord = 0, twist = 0;
    double ac_offset = 0;  // chordwise position of the quarter chord relative to the pitch axis (+ to LE), m
};
std::vector<AeroStrip> aeroStrips(const BladeDefinition& blade, int n_strips);

}  // namespace whirl::sim

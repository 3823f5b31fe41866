// Reference description -> beam elements (section properties at the element midpoints, in B) and aerodynamic strips.
#include "whirl/sim/blade_mesh.hpp"

#include "whirl/propeller/section_frame.hpp"

namespace whirl::sim {

BladeMesh discretiseBlade(const BladeDefinition& blade, double collective) {
    BladeMesh mesh;
    const int ne = blade.n_elements;
    const double r0 = blade.rootRadius(), L = blade.length();
    for (int i = 0; i <= ne; ++i) {
        const double r = r0 + L * i / ne;
        mesh.node_r.push_back(r);
        mesh.node_beta.push_back(collective + blade.twistAt(r));
    }
    for (int e = 0; e < ne; ++e) {
        BeamElementData el;
        el.x1 = mesh.node_r[e];
        el.x2 = mesh.node_r[e + 1];
        const double rm = 0.5 * (el.x1 + el.x2);
        el.beta = collective + blade.twistAt(rm);
        el.stiffness_B = propeller::stiffnessInB(blade.stiffnessAt(rm), el.beta);
        el.mass_B = propeller::massInB(blade.massAt(rm), el.beta);
        mesh.elements.push_back(el);
    }
    return mesh;
}

std::vector<AeroStrip> aeroStrips(const BladeDefinition& blade, int n_strips) {
    std::vector<AeroStrip> strips;
    const double r0 = blade.rootRadius(), w = blade.length() / n_strips;
    for (int i = 0; i < n_strips; ++i) {
        AeroStrip s;
        s.r = r0 + (i + 0.5) * w;
        s.width = w;
        s.chord = blade.chordAt(s.r);
        s.twist = blade.twistAt(s.r);
        s.ac_offset = (blade.pitchAxisAt(s.r) - 0.25) * s.chord;
        strips.push_back(s);
    }
    return strips;
}

}  // namespace whirl::sim

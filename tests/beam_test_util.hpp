// Helpers for the blade/beam tests: uniform blades built from model-file text (so the tests also
// exercise the file path), and access to the tip of the FE solution.
#pragma once

#include <string>

#include <fmt/format.h>

#include "whirl/propeller/model_file.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/blade_mesh.hpp"

namespace whirl::test {

struct UniformSection {
    double EA = 1e6, EI_flap = 1, EI_lag = 1, GJ = 1, GA_flap = 1e6, GA_lag = 1e6;
    double mass = 1, i_flap = 1e-6, i_lag = 1e-6;
    double chord = 0.1, twist_deg = 0;
    std::string extra;  // further station keys, e.g. "ea_normal: 0.01, "
};

inline std::string stationLine(double r, const UniformSection& s) {
    return fmt::format(
        "    - {{r: {:.17g}, chord: {}, twist: {}, {}EA: {:.17g}, EI_flap: {:.17g}, EI_lag: {:.17g}, GJ: {:.17g}, "
        "GA_flap: {:.17g}, GA_lag: {:.17g}, mass: {:.17g}, i_flap: {:.17g}, i_lag: {:.17g}}}\n",
        r, s.chord, s.twist_deg, s.extra, s.EA, s.EI_flap, s.EI_lag, s.GJ, s.GA_flap, s.GA_lag, s.mass, s.i_flap, s.i_lag);
}

inline propeller::BladeDefinition uniformBlade(double r0, double L, int n_elements, const UniformSection& s,
                                         double k_scale = 1, double m_scale = 1) {
    const std::string text = fmt::format(
        "kind: blade\nname: test\nblade:\n  n_elements: {}\n  k_scale: {}\n  m_scale: {}\n  damping_ratio: 0\n  stations:\n{}{}",
        n_elements, k_scale, m_scale, stationLine(r0, s), stationLine(r0 + L, s));
    return propeller::parseModelText(text, "test.yaml").blade;
}

inline sim::BeamModel uniformBeam(double r0, double L, int n_elements, const UniformSection& s, double collective = 0) {
    return sim::BeamModel(sim::discretiseBlade(uniformBlade(r0, L, n_elements, s), collective));
}

// Index of DOF d (0..5) of node i (1..n) among the free DOFs.
inline int dof(int node, int d) { return 6 * (node - 1) + d; }

}  // namespace whirl::test

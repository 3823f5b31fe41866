// The Houbolt-Reed inputs of a propeller file.
#include "whirl/propeller/hr_inputs.hpp"

#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/model_file.hpp"

namespace whirl::propeller {

HouboltReedInputs houboltReedInputs(const std::string& path) {
    const PropellerDefinition p = loadPropeller(path);
    HouboltReedInputs h;
    h.rho = p.operating.rho;
    h.n_blades = p.n_blades;
    h.radius = p.tipRadius();
    h.omega = p.omega;
    h.rotation = p.rotation;
    h.lift_slope = p.aero.cl_alpha;
    const double r0 = p.blade.rootRadius(), r1 = p.blade.tipRadius();
    for (int i = 0; i < 41; ++i) {
        const double r = r0 + (r1 - r0) * i / 40.0;
        h.r.push_back(r);
        h.chord.push_back(p.blade.chordAt(r));
    }
    const PropellerMassProperties mp = propellerMassProperties(p, p.collectiveFor(p.nominal_pitch_075));
    h.polar_inertia = mp.inertia_P[0][0] + p.extra_polar_inertia;
    return h;
}

}  // namespace whirl::propeller

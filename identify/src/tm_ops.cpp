// The TM mass removal with the embedded propeller model's mass properties (see identify/tm_ops.hpp); the
// operation itself is whirl::tm::removeMass (tm/).
#include "whirl/identify/tm_ops.hpp"

#include <cmath>

#include "whirl/error.hpp"
#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/model_file.hpp"

namespace whirl::identify {

PropellerMassPerSpeed propellerMassOf(const tm::TransferMatrixSet& t, const std::string& file) {
    if (t.model_text.empty()) throw Error(file + ": the TM file carries no model text; cannot remove the propeller mass");
    propeller::ModelFile mf = propeller::parseModelText(t.model_text, file + " (embedded model)");
    if (!mf.propeller) throw Error(file + ": the embedded model is not a propeller");
    propeller::PropellerDefinition p = *mf.propeller;
    p.blade.k_scale = t.k_scale;
    p.blade.m_scale = t.m_scale;
    PropellerMassPerSpeed out;
    for (std::size_t iv = 0; iv < t.nV(); ++iv) {
        // the blade angle of this speed's own trim (the blades' inertia about the hub turns with it); the nominal
        // pitch where the file records none (a TM interpolated in V)
        const double pitch = iv < t.trim_pitch_075.size() && std::isfinite(t.trim_pitch_075[iv]) ? t.trim_pitch_075[iv] : p.nominal_pitch_075;
        const propeller::PropellerMassProperties pm = propeller::propellerMassProperties(p, p.collectiveFor(pitch));
        out.m.push_back(pm.total_mass);
        out.Ip.push_back(pm.inertia_P[0][0]);
        out.It.push_back(pm.inertia_P[1][1]);
    }
    return out;
}

void removePropellerMass(tm::TransferMatrixSet& t, const std::string& who, bool axial) {
    const PropellerMassPerSpeed pm = propellerMassOf(t, who);
    tm::removeMass(t, pm.m, pm.Ip, pm.It, axial);
}

}  // namespace whirl::identify

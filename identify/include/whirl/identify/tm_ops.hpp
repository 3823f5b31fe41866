// TM post-processing that needs the propeller model: the mass removal with the mass properties of the TM
// file's embedded propeller (Simbody model of sim/). Every other operation lives in whirl_common
// (whirl/tm_ops.hpp, namespace whirl::tm) so that flutter/ runs the same code; it is re-exported here.
#pragma once

#include <string>

#include "whirl/tm_file.hpp"
#include "whirl/tm_ops.hpp"

namespace whirl::identify {

using tm::Mat6;
using tm::applyMask;
using tm::convertUnits;
using tm::flipRotationSense;
using tm::interpolateV;
using tm::removeMass;
using tm::rotateAxes;
using tm::rotationFlipSigns;
using tm::thesisA2Signs;
using tm::turnXY180;

// The propeller's mass, polar and transverse inertia about the hub (kg, kg m^2) per speed of a TM set, from its
// embedded model (with its k_scale / m_scale) at each speed's own trim pitch (trim/pitch_075; the model's nominal
// pitch where none is recorded). Of the diagonal mass matrix about the hub (thesis Eq. 4.2) the mass does not depend
// on the pitch; the polar and transverse inertia do, through each section's second-moment tensor turned by its blade
// angle (propeller::propellerMassProperties; on the reference blade Ip and It change by 0.16 % between 20 and 50 deg). `who`
// names the file in errors.
struct PropellerMassPerSpeed {
    std::vector<double> m, Ip, It;  // nV values each
};
PropellerMassPerSpeed propellerMassOf(const tm::TransferMatrixSet& tm, const std::string& who);
// tm::removeMass (thesis Eq. 4.2-4.3) with propellerMassOf, each speed with its own mass properties.
void removePropellerMass(tm::TransferMatrixSet& tm, const std::string& who, bool axial);

}  // namespace whirl::identify

// The simulation is built on the propeller's reference description (whirl_propeller,
// whirl/propeller/description.hpp); its types keep their short names in whirl::sim.
#pragma once

#include "whirl/propeller/description.hpp"

namespace whirl::sim {

using propeller::AeroDefinition;
using propeller::BladeDefinition;
using propeller::HubDefinition;
using propeller::Mat3;
using propeller::Mat6;
using propeller::OperatingDefinition;
using propeller::PropellerDefinition;
using propeller::SectionMass;
using propeller::Station;
using propeller::Vec3;

}  // namespace whirl::sim

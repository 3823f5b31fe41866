// The TM mass removal with the mass properties of the TM file's embedded propeller (the model of sim/): above sim,
// so here. The operation itself and every other TM operation are whirl::tm's (whirl/tm/ops.hpp), the same code in
// `whirl tm` and the flutter loader.
#pragma once

#include <string>
#include <vector>

#include "whirl/tm/ops.hpp"
#include "whirl/tm/set.hpp"

namespace whirl::identify {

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

// Mass properties of one blade and of the propeller (all blades + hub) from the reference description.
#pragma once

#include "whirl/propeller/description.hpp"

namespace whirl::propeller {

// Mass properties of one blade from the reference description (exact integral of the linearly
// interpolated sections), about the hub centre, in B.
struct BladeMassProperties {
    double mass = 0;           // kg
    double first_moment = 0;   // kg m (radial), = mass * cg radius
    Mat3 inertia_B{};          // kg m^2 about the hub centre, in B
};
BladeMassProperties bladeMassProperties(const BladeDefinition& blade, double collective);

// Propeller (all blades + hub) mass and inertia about the hub centre in P.
struct PropellerMassProperties {
    double blade_mass = 0, total_mass = 0;
    double blades_polar = 0, blades_transverse = 0;  // all blades, about x_P and about y_P
    Mat3 inertia_P{};                                // blades + hub, in P
    double polar_compensation = 0;  // added to the hub to keep the polar inertia under m_scale
};
PropellerMassProperties propellerMassProperties(const PropellerDefinition& prop, double collective);

}  // namespace whirl::propeller

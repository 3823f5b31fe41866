// Section properties from the section frame S into the blade frame B (whirl/conventions.hpp): S is B turned about
// e1 by the blade angle beta (collective + twist), so the rotation from S to B is about e1 by -beta.
#pragma once

#include "whirl/propeller/description.hpp"

namespace whirl::propeller {

// Section mass (centre of mass, second-moment tensor) of a section of blade angle beta (rad), in B.
SectionMass massInB(const SectionMass& s_S, double beta);
// 6x6 section stiffness of a section of blade angle beta (rad), in B (force and moment parts turned alike).
Mat6 stiffnessInB(const Mat6& C_S, double beta);

}  // namespace whirl::propeller

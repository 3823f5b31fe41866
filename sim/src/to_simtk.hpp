// Whirl's plain vectors in SimTK's types (private header of whirl_sim; SimTK types, never include next to Eigen).
#pragma once

#include <Simbody.h>

#include "whirl/sim/reference_description.hpp"

namespace whirl::sim {

inline SimTK::Vec3 toSim(const whirl::sim::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

}  // namespace whirl::sim

// The crossings of the tracked branches located in V (solver.hpp: findFlutterPoints, the refinement of
// solveFlutter). Private header of whirl_flutter.
#pragma once

#include "refinement.hpp"
#include "tracker.hpp"

#include "whirl/flutter/model.hpp"
#include "whirl/flutter/solver.hpp"

#include <vector>

namespace whirl::flutter::detail {

// The flutter points of res (found by findFlutterPoints) located on their branches: a crossing of
// [V_i, V_i+1] by TOMS 748 on sigma(V), each evaluation a root refined from the nearer bracketing root of
// `states` (the roots per speed); a point already unstable at the first speed is a warning; divergence crossings
// are left to the static stiffness (mergeDivergence). Without opt.refine_crossings only the extrapolated flags.
void refineCrossings(const ModalModel& model, const SolverOptions& opt, const std::vector<std::vector<Root>>& states, Tracker& tr,
                     FlutterResult& res);

}  // namespace whirl::flutter::detail

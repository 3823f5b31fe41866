// The discussion of a study report, generated from the run's numbers: calibration against the thesis' HR speed,
// TM rigid vs HR, blade elasticity, mass vs stiffness, C_D,min, lift lag (with the table "Strip aerodynamics"),
// trims, masks, slipstream factors and stability maps at a common speed.
#pragma once

#include <string>

#include "whirl/study/run.hpp"

namespace whirl::study {

struct Discussion {
    std::string text;      // the bullets under "## Discussion"
    std::string lift_lag;  // the section "Strip aerodynamics: quasi-steady vs Jones-Wagner lift lag" ("": no pair)
};

Discussion discuss(const RunResult& r);

}  // namespace whirl::study

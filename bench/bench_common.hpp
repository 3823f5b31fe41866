// Shared by the identification benchmarks: the reference propeller and the table of measured figures that each
// program's main() turns into ratios after the benchmarks ran.
#pragma once

#include <map>
#include <string>

#include "whirl/sim/blade.hpp"

namespace whirl::bench {

inline const sim::PropellerDefinition& reference() {
    static const sim::PropellerDefinition p = sim::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}

inline std::map<std::string, double>& results() {
    static std::map<std::string, double> m;
    return m;
}

}  // namespace whirl::bench

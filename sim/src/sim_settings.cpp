// The simulation settings' enumerations (whirl/sim/sim_settings.hpp): their names and parsers.
#include "whirl/sim/sim_settings.hpp"

#include "whirl/error.hpp"

namespace whirl::sim {

const char* toString(BladeModel b) { return b == BladeModel::Rigid ? "rigid" : b == BladeModel::Modal ? "modal" : "chain"; }
const char* toString(Inflow i) { return i == Inflow::Momentum ? "momentum" : "none"; }
const char* toString(StepPolicy p) { return p == StepPolicy::Free ? "free" : p == StepPolicy::Bdf ? "bdf" : "capped"; }
StepPolicy parseStepPolicy(const std::string& s) {
    if (s == "free") return StepPolicy::Free;
    if (s == "capped") return StepPolicy::Capped;
    if (s == "bdf") return StepPolicy::Bdf;
    throw InputError("command line", 0, "--step", "must be one of free|capped|bdf", s);
}
Inflow parseInflow(const std::string& s) {
    if (s == "none") return Inflow::None;
    if (s == "momentum") return Inflow::Momentum;
    throw InputError("command line", 0, "--inflow", "must be one of none|momentum", s);
}

}  // namespace whirl::sim

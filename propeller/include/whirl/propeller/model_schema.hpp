// The schemas of the propeller and blade model files (`kind: propeller`, `kind: blade`): every key declared once
// with type, unit, default and range (docs/model-files.md is generated from these declarations).
#pragma once

#include <vector>

#include "whirl/schema.hpp"

namespace whirl::propeller {

const schema::Schema& propellerFileSchema();
const schema::Schema& bladeFileSchema();
std::vector<const schema::Schema*> modelFileSchemas();

}  // namespace whirl::propeller

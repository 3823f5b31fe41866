// Propeller and blade model files: read with their schemas (whirl/propeller/model_schema.hpp) into the reference
// description (whirl/propeller/description.hpp), with the semantic checks the schema cannot express.
#pragma once

#include <optional>
#include <string>

#include "whirl/propeller/description.hpp"
#include "whirl/schema.hpp"

namespace whirl::propeller {

// A model file: a propeller (kind: propeller) or a standalone blade (kind: blade).
struct ModelFile {
    std::string kind;  // "propeller" | "blade"
    std::string name, description;
    std::optional<PropellerDefinition> propeller;
    BladeDefinition blade;
};

// Read `kind:` and parse the file with its schema; semantic checks (stations increasing, stiffness
// positive, ...) throw whirl::InputError naming file, line and key.
ModelFile loadModelFile(const std::string& path);
ModelFile parseModelText(const std::string& text, const std::string& filename);  // same, from a text
PropellerDefinition loadPropeller(const std::string& path);  // error if the file is not a propeller
BladeDefinition parseBlade(const schema::Record& blade);

}  // namespace whirl::propeller

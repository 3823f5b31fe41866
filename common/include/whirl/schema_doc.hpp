// The model-file reference generated from the schema declarations (schema.hpp): `whirl schema` prints it,
// docs/model-files.md is its Markdown form (a test checks that the file is current).
#pragma once

#include <string>
#include <vector>

#include "whirl/schema.hpp"

namespace whirl::schema {

// Plain-text reference (one line per key) of a set of schemas.
std::string toText(const std::vector<const Schema*>& roots);

// Markdown reference of a set of schemas (sub-schemas included once each, in order of appearance).
std::string toMarkdown(const std::vector<const Schema*>& roots, const std::string& title);

}  // namespace whirl::schema

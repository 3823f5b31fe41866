// YAML text of model files: the one reader of files and YAML documents under the schema layer (record.hpp).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace whirl::schema {

// Read a whole file; throws whirl::Error naming the file when it cannot be read.
std::string readTextFile(const std::string& path);

// The one YAML reader of Whirl: exactly one document of valid UTF-8 text. Malformed YAML, a second
// document ('---'), text after the end of the document and a ',' outside a flow collection (on which
// yaml-cpp 0.7's own multi-document reader never returns) are InputErrors naming the file and line.
YAML::Node loadYamlText(const std::string& text, const std::string& filename);
YAML::Node loadYamlFile(const std::string& path);

}  // namespace whirl::schema

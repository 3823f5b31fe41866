// The inputs a run's generated model files refer to: copied into the run folder and named relative to the
// generated file, so an output folder can be moved with the inputs it copied.
#pragma once

#include <string>

namespace whirl::study {

// `target` as a path relative to the folder of the file `from`.
std::string relativeTo(const std::string& target, const std::string& from);

// Copy of an input file into DIR/inputs/ (same name; a different file of that name is kept apart by a hash
// suffix); returns its path.
std::string copyInput(const std::string& file, const std::string& dir);

}  // namespace whirl::study

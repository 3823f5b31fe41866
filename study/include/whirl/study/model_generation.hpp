// Analysis-model generation of a study run: the modal model file of one analysis, written from the study's
// structure file (models/<analysis>.yaml of the run folder).
#pragma once

#include <string>
#include <vector>

#include "whirl/study/study_file.hpp"

namespace whirl::study {

// The structure file with the flutter section of the study and its propeller attachments set up for one analysis;
// the files it refers to (propeller files, hub modes, TM files) are copied into DIR/inputs/ and every path is
// relative to the generated file, so the output folder can be moved. For a TM analysis every attachment whose
// propeller_file is the study's propeller gets the analysis' TM set (identical propellers share it; each keeps
// its own hub_modes / node_axes, so the TM is turned onto its own axes, and its own rotation: one turning
// against the study's propeller takes the mirrored TM, mirror: true). Attachments of other propellers keep
// their own model; the generated file's header says which.
// mask: the TM attachments' mask (thesis §4.1.4); slipstream false: the airframe aerodynamics' slipstream factors
// (aero.slipstreams) are removed from this analysis.
void writeModel(const Study& st, const std::string& path, const std::string& tm_file, double rho, const std::vector<double>& speeds,
                const std::string& dir, const std::string& mask = "none", bool slipstream = false);

}  // namespace whirl::study

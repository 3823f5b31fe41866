// The flutter-mode plots of an aircraft study and their section of the report.
#pragma once

#include <string>
#include <vector>

#include "whirl/study/onsets.hpp"
#include "whirl/study/plots.hpp"

namespace whirl::study {

// Aircraft studies (the structure is an airframe stick model, exported with its airframe_geometry.json): per analysis
// the V-g-f of its elastic modes, the modes with a flutter point in colour and a close-up at each crossing
// (scripts/plot_vgf.py --closeups), and a sketch of each flutter onset's mode shape (scripts/plot_modeshape.py).
// Writes plots/vgf_<analysis>.png and plots/shape_<analysis>_<k>.png (k: the point's place in flutter.json) and
// returns the report's section.
std::string airframeFlutterPlots(const std::vector<Analysis>& an, const std::string& dir, const std::string& geometry,
                                 const PlotSetup& plots);

}  // namespace whirl::study

// The plots of a study run: scripts/plot_*.py (matplotlib, Agg) run by the system's Python, their messages
// appended to the run's plot log. A missing plot is a warning of the run, never its failure.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace whirl::study {

struct PlotSetup {
    std::function<std::string()> scripts_dir;  // Whirl's scripts folder (asked for at each plot)
    std::string log;                           // the plot log (plots/plot.log of the run folder)
};

// Run a plot script; returns "" on success, else the reason (the script's message is in the log).
std::string plot(const PlotSetup& p, const std::string& script, const std::vector<std::string>& args);

}  // namespace whirl::study

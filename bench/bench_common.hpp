// Shared by the identification benchmarks: the reference propeller, the full TM set of one configuration and its
// timing, and the table of measured figures that each program's main() turns into ratios after the benchmarks ran.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "whirl/identify/sweep.hpp"
#include "whirl/propeller/model_file.hpp"

namespace whirl::bench {

inline const propeller::PropellerDefinition& reference() {
    static const propeller::PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}

inline std::map<std::string, double>& results() {
    static std::map<std::string, double> m;
    return m;
}

// The full TM set of the benchmarks: the reference propeller with the identification settings `set`, windmilling
// trim, 25 speeds 0.2..1.4 V_D, no linearity check.
inline identify::ConfigSpec windmillTmSet(const std::string& name, const identify::IdentifySettings& set) {
    identify::ConfigSpec c;
    c.name = name;
    c.prop = reference();
    c.set = set;
    c.set.sim.rho = c.prop.operating.rho;
    c.trim = "windmill";
    c.linearity = identify::LinearityCheck::None;
    for (int i = 0; i <= 24; ++i) c.v.push_back((0.2 + 0.05 * i) * c.prop.operating.v_dive);
    return c;
}

// Wall seconds of the sweep of c with `jobs` jobs into a fresh folder `folder` under the temporary directory (the
// benchmark's iterations averaged); the folder is removed afterwards.
inline double timeSweep(benchmark::State& st, const identify::ConfigSpec& c, int jobs, const std::string& folder) {
    const std::string dir = (std::filesystem::temp_directory_path() / folder).string();
    double w = 0;
    int n = 0;
    for (auto _ : st) {
        std::filesystem::remove_all(dir);
        identify::SweepOptions o;
        o.out_dir = dir;
        o.jobs = jobs;
        const auto t0 = std::chrono::steady_clock::now();
        auto r = identify::runSweep({c}, o);
        benchmark::DoNotOptimize(r.data());
        w += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++n;
    }
    std::filesystem::remove_all(dir);
    return w / n;
}

}  // namespace whirl::bench

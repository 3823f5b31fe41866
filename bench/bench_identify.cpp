// Identification speed (issue 4): in one run, on this machine,
//   * one modal pulse run: PropellerSimulation::simulate of the reference propeller (3 modes, windmilling at
//     V_D) under the default pulse (raised cosine 1/30 s, 50 samples per width, 50 widths = 1.67 s simulated);
//   * a full modal TM set of one configuration: 25 speeds 0.2..1.4 V_D, windmilling trim, reference + y + theta
//     pulse runs per speed (identify::runSweep into a fresh folder), with --jobs 1 and --jobs 2;
// and the speed-up jobs 2 / jobs 1. Goal (issue 4): the full set under 60 s on 2 cores, speed-up >= 1.8.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "whirl/identify/sweep.hpp"
#include "whirl/sim/trim.hpp"

using namespace whirl;

namespace {
const sim::PropellerDefinition& reference() {
    static const sim::PropellerDefinition p = sim::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}
std::map<std::string, double>& wall() {
    static std::map<std::string, double> m;
    return m;
}

identify::ConfigSpec modalSet() {
    identify::ConfigSpec c;
    c.name = "bench_modal";
    c.prop = reference();
    c.set.sim.blades = sim::BladeModel::Modal;
    c.set.sim.n_modes = 3;
    c.set.sim.rho = c.prop.operating.rho;
    c.trim = "windmill";
    c.linearity = identify::LinearityCheck::None;
    for (int i = 0; i <= 24; ++i) c.v.push_back((0.2 + 0.05 * i) * c.prop.operating.v_dive);
    return c;
}

void BM_ModalPulseRun(benchmark::State& st) {
    const identify::ConfigSpec c = modalSet();
    sim::SimSettings s = c.set.sim;
    s.threads = 1;
    s.v = c.prop.operating.v_dive;
    s.pitch_075 = sim::trimPropeller(c.prop, s, sim::TrimLaw::Windmill, c.prop.operating, s.v).pitch_075;
    sim::PropellerSimulation sim(c.prop, s);
    sim.solveSteady();
    const identify::PulseSettings& ps = c.set.pulse;
    double w = 0;
    int n = 0;
    for (auto _ : st) {
        const auto t0 = std::chrono::steady_clock::now();
        auto r = sim.simulate(identify::pulseMotion(ps, 4, ps.amplitude), ps.record(), ps.dt(), 0.5 * ps.dt());
        benchmark::DoNotOptimize(r.data());
        w += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++n;
    }
    st.counters["simulated_s"] = ps.record();
    wall()["pulse"] = w / n;
}

void BM_FullModalTmSet(benchmark::State& st) {
    const int jobs = static_cast<int>(st.range(0));
    const std::string dir = (std::filesystem::temp_directory_path() / ("whirl-bench-identify-" + std::to_string(jobs))).string();
    double w = 0;
    int n = 0;
    for (auto _ : st) {
        std::filesystem::remove_all(dir);
        identify::SweepOptions o;
        o.out_dir = dir;
        o.jobs = jobs;
        const auto t0 = std::chrono::steady_clock::now();
        auto r = identify::runSweep({modalSet()}, o);
        benchmark::DoNotOptimize(r.data());
        w += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++n;
    }
    std::filesystem::remove_all(dir);
    wall()["jobs" + std::to_string(jobs)] = w / n;
}
}  // namespace

BENCHMARK(BM_ModalPulseRun)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_FullModalTmSet)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    auto& m = wall();
    if (m.count("pulse") && m.count("jobs1") && m.count("jobs2"))
        std::printf("modal pulse run %.2f s wall (%.2f s simulated); full modal TM set (25 V x 3 runs): jobs 1 %.1f s, jobs 2 %.1f s, "
                    "speed-up %.2f (goal: < 60 s on 2 cores, >= 1.8)\n",
                    m["pulse"], identify::PulseSettings().record(), m["jobs1"], m["jobs2"], m["jobs1"] / m["jobs2"]);
    benchmark::Shutdown();
    return 0;
}

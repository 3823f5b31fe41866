// Simulation speed of the Simbody propeller (issue 3): wall seconds per simulated second for rigid, modal
// (3 modes) and chain (12 segments) blades, the reference propeller (models/propeller.yaml) at
// V = 142 m/s, pitch_075 = 40 deg, sea level, from the steady state under the SPEC §4 hub pulse (theta,
// 5e-4 rad, raised cosine of width 1/30 s), RK-Merson at the default accuracy (SimSettings::accuracy).
//
// One System with all five blades, one core (SimSettings::threads = 1, as the identification runs it; the
// first 0.5 s after the pulse, where the blade response is largest). Reported per configuration:
//   wall_per_sim_s  wall-clock seconds per simulated second on this machine;
//   cpu_per_sim_s   process CPU seconds per simulated second.
// After the benchmarks the ratios chain/modal and modal/rigid of the one-core figure are printed, and the
// cost of the step policy before free stepping (steps capped at the output interval: "old", StepPolicy::Capped)
// against free steps (StepPolicy::Free, the default), both at accuracy 1e-6, for modal and chain blades.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>

#include "whirl/propeller/model_file.hpp"
#include "whirl/sim/propeller_sim.hpp"

using namespace whirl;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() {
    static const PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}
std::map<std::string, double>& onecore() {
    static std::map<std::string, double> m;
    return m;
}

void runSim(benchmark::State& st, BladeModel model, int n, double t_sim, const char* name, bool old = false) {
    SimSettings set;
    if (old) set.step = StepPolicy::Capped;
    set.blades = model;
    set.n_modes = model == BladeModel::Modal ? n : set.n_modes;
    set.n_segments = model == BladeModel::Chain ? n : set.n_segments;
    set.v = 142.0;
    set.rho = 1.255;
    set.pitch_075 = 40 * kDegToRad;
    set.threads = 1;  // one System with all five blades on one core (the identification's configuration)
    PropellerSimulation sim(reference(), set);
    sim.solveSteady();
    const HubMotion pulse = HubMotion::raisedCosine(4, 5e-4, 1.0 / 30);
    double wall = 0, cpu = 0;
    int iters = 0;
    for (auto _ : st) {
        const auto w0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        auto h = sim.simulate(pulse, t_sim, 1.0 / 30 / 40);
        benchmark::DoNotOptimize(h.data());
        cpu += double(std::clock() - c0) / CLOCKS_PER_SEC;
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        ++iters;
    }
    st.counters["wall_per_sim_s"] = wall / iters / t_sim;
    st.counters["cpu_per_sim_s"] = cpu / iters / t_sim;
    st.counters["sim_s"] = t_sim;
    onecore()[name] = cpu / iters / t_sim;
}

void BM_Rigid(benchmark::State& st) { runSim(st, BladeModel::Rigid, 0, 1.0, "rigid"); }
void BM_Modal3(benchmark::State& st) { runSim(st, BladeModel::Modal, 3, 0.5, "modal3"); }
void BM_Chain12(benchmark::State& st) { runSim(st, BladeModel::Chain, 12, 0.1, "chain12"); }
void BM_Modal3Old(benchmark::State& st) { runSim(st, BladeModel::Modal, 3, 0.5, "modal3old", true); }
void BM_Chain12Old(benchmark::State& st) { runSim(st, BladeModel::Chain, 12, 0.1, "chain12old", true); }
}  // namespace

BENCHMARK(BM_Rigid)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Modal3)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Chain12)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Modal3Old)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Chain12Old)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    auto& m = onecore();
    if (m.count("rigid") && m.count("modal3") && m.count("chain12"))
        std::printf("one core, s per simulated s: rigid %.3f, modal(3) %.3f, chain(12) %.2f; modal/rigid %.1f, chain/modal %.1f, "
                    "chain/rigid %.0f\n",
                    m["rigid"], m["modal3"], m["chain12"], m["modal3"] / m["rigid"], m["chain12"] / m["modal3"],
                    m["chain12"] / m["rigid"]);
    for (const char* b : {"modal3", "chain12"})
        if (m.count(b) && m.count(std::string(b) + "old"))
            std::printf("%s: capped steps %.3f, free steps %.3f CPU s per simulated s: old/new %.2f (chain goal >= 5)\n", b,
                        m[std::string(b) + "old"], m[b], m[std::string(b) + "old"] / m[b]);
    benchmark::Shutdown();
    return 0;
}

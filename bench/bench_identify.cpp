// Identification speed: in one run, on this machine, the identification's settings (free steps, accuracy 1e-4:
// identify::identificationSimDefaults; the steady loads for the reference run) against the settings before free
// stepping (steps capped at the sample interval, accuracy 1e-6, a simulated reference run), in the same run:
//   * one modal pulse run: PropellerSimulation::simulate of the reference propeller (3 and 6 modes, windmilling
//     at V_D) under the default pulse (raised cosine 1/30 s, 50 samples per width, 50 widths = 1.67 s simulated),
//     one core: simulated seconds per CPU second ("x real time");
//   * a full modal TM set of one configuration: 25 speeds 0.2..1.4 V_D, windmilling trim, reference + y + theta
//     pulse runs per speed (identify::runSweep into a fresh folder), with --jobs 1 and --jobs 2 (the old settings
//     with --jobs 2 only: a minute more);
// and the ratios; and the same with the implicit BDF stepping (SUNDIALS CVODE, StepPolicy::Bdf, accuracy 1e-4);
//   * one chain-blade pulse run (12 segments, 0.4 s simulated, one core): free RK-Merson steps at 1e-8 against BDF
//     at 1e-4 (scaled states), CPU s per simulated s, steps and realizations (right-hand sides), in the same run.
// Goals: a pulse run >= 10x real time, the full set < 10 s on 2 cores, speed-up 1 -> 2 jobs >= 1.8.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "bench_common.hpp"
#include "whirl/identify/sweep.hpp"
#include "whirl/sim/trim.hpp"

using namespace whirl;

namespace {
using whirl::bench::reference;
std::map<std::string, double>& wall() { return whirl::bench::results(); }

// variant: 0 the identification's settings (free RK-Merson steps), 1 the settings before free stepping, 2 BDF steps
identify::ConfigSpec modalSet(int variant = 0, int n_modes = 3) {
    const bool old = variant == 1;
    identify::IdentifySettings set;
    set.sim.blades = sim::BladeModel::Modal;
    set.sim.n_modes = n_modes;
    if (old) {
        set.reference_run = true;
        set.sim.step = sim::StepPolicy::Capped;
        set.sim.accuracy = 1e-6;
    }
    if (variant == 2) set.sim.step = sim::StepPolicy::Bdf;
    return whirl::bench::windmillTmSet("bench_modal", set);
}

std::string policy(int variant) { return variant == 1 ? "old" : variant == 2 ? "bdf" : "new"; }

// CPU seconds of one theta pulse run of the default shape (the benchmark's iterations averaged), the integrator's work
// of the last in stats
double timeThetaPulses(benchmark::State& st, const sim::PropellerSimulation& sim, const identify::PulseSettings& ps,
                       sim::SimulationStats& stats) {
    double cpu = 0;
    int n = 0;
    for (auto _ : st) {
        const std::clock_t c0 = std::clock();
        auto r = sim.simulate(identify::pulseMotion(ps, 4, ps.amplitude), ps.record(), ps.dt(), 0.5 * ps.dt(), &stats);
        benchmark::DoNotOptimize(r.data());
        cpu += double(std::clock() - c0) / CLOCKS_PER_SEC;
        ++n;
    }
    return cpu / n;
}

// args: n_modes, variant (0: free steps, 1: capped steps at accuracy 1e-6, 2: BDF)
void BM_ModalPulseRun(benchmark::State& st) {
    const int n_modes = static_cast<int>(st.range(0));
    const int old = static_cast<int>(st.range(1));
    const identify::ConfigSpec c = modalSet(old, n_modes);
    sim::SimSettings s = c.set.sim;
    s.threads = 1;
    s.v = c.prop.operating.v_dive;
    s.pitch_075 = sim::trimPropeller(c.prop, s, sim::TrimLaw::Windmill, c.prop.operating, s.v).pitch_075;
    sim::PropellerSimulation sim(c.prop, s);
    sim.solveSteady();
    const identify::PulseSettings& ps = c.set.pulse;
    sim::SimulationStats stats;
    const double cpu_run = timeThetaPulses(st, sim, ps, stats);
    st.counters["simulated_s"] = ps.record();
    st.counters["x_real_time"] = ps.record() / (cpu_run);
    st.counters["steps"] = static_cast<double>(stats.steps);
    st.counters["realizations"] = static_cast<double>(stats.realizations);
    wall()["pulse" + std::to_string(n_modes) + policy(old)] = cpu_run;
}

// One chain-blade pulse run (12 segments, theta pulse of the default shape, 12 widths = 0.4 s simulated, the
// regression test's chain case: V = 142 m/s, pitch_075 = 41 deg), one core, at the identification's accuracy
// (identify::identificationAccuracy: free steps 1e-8, BDF 1e-4 on its scaled states). args: variant (0: free
// RK-Merson steps, 2: BDF)
void BM_ChainPulseRun(benchmark::State& st) {
    const int variant = static_cast<int>(st.range(0));
    sim::SimSettings s = identify::identificationSimDefaults();
    s.blades = sim::BladeModel::Chain;
    s.n_segments = 12;
    s.rho = reference().operating.rho;
    s.v = 142.0;
    s.pitch_075 = 41 * kDegToRad;
    s.threads = 1;
    if (variant == 2) s.step = sim::StepPolicy::Bdf;
    s.accuracy = identify::identificationAccuracy(s);  // free steps 1e-8 (unscaled joint states), BDF 1e-4 (scaled)
    sim::PropellerSimulation sim(reference(), s);
    sim.solveSteady();
    identify::PulseSettings ps;
    ps.record_widths = 12;
    sim::SimulationStats stats;
    const double cpu_run = timeThetaPulses(st, sim, ps, stats);
    st.counters["simulated_s"] = ps.record();
    st.counters["cpu_per_sim_s"] = cpu_run / ps.record();
    st.counters["steps"] = static_cast<double>(stats.steps);
    st.counters["attempts"] = static_cast<double>(stats.attempts);
    st.counters["realizations"] = static_cast<double>(stats.realizations);
    wall()["chain" + policy(variant)] = cpu_run / ps.record();
    wall()["chainsteps" + policy(variant)] = static_cast<double>(stats.steps);
    wall()["chainrhs" + policy(variant)] = static_cast<double>(stats.realizations);
}

// args: jobs, variant
void BM_FullModalTmSet(benchmark::State& st) {
    const int jobs = static_cast<int>(st.range(0));
    const int old = static_cast<int>(st.range(1));
    wall()["jobs" + std::to_string(jobs) + policy(old)] =
        whirl::bench::timeSweep(st, modalSet(old), jobs, "whirl-bench-identify-" + std::to_string(jobs) + policy(old));
}
}  // namespace

BENCHMARK(BM_ModalPulseRun)->Args({3, 1})->Args({3, 0})->Args({3, 2})->Args({6, 1})->Args({6, 0})->Args({6, 2})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ChainPulseRun)->Arg(0)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_FullModalTmSet)->Args({1, 0})->Args({2, 0})->Args({2, 1})->Args({1, 2})->Args({2, 2})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    auto& m = wall();
    const double T = identify::PulseSettings().record();
    for (int n : {3, 6})
        if (m.count("pulse" + std::to_string(n) + "old") && m.count("pulse" + std::to_string(n) + "new")) {
            const double a = m["pulse" + std::to_string(n) + "old"], b = m["pulse" + std::to_string(n) + "new"];
            std::printf("modal pulse run, %d modes, one core (%.2f s simulated): old %.3f s CPU (%.1fx real time), new %.3f s CPU "
                        "(%.1fx real time; goal >= 10x), new/old speed-up %.2f\n",
                        n, T, a, T / a, b, T / b, a / b);
            if (m.count("pulse" + std::to_string(n) + "bdf")) {
                const double c = m["pulse" + std::to_string(n) + "bdf"];
                std::printf("modal pulse run, %d modes, one core, BDF steps: %.3f s CPU (%.1fx real time), BDF/free speed-up %.2f\n", n, c,
                            T / c, b / c);
            }
        }
    if (m.count("chainnew") && m.count("chainbdf"))
        std::printf("chain pulse run, 12 segments, one core: free RK-Merson (1e-8) %.2f CPU s per simulated s (%.0f steps, "
                    "%.0f realizations), BDF (1e-4) %.2f (%.0f steps, %.0f realizations incl. Jacobians), free/BDF %.2f (goal >= 5)\n",
                    m["chainnew"], m["chainstepsnew"], m["chainrhsnew"], m["chainbdf"], m["chainstepsbdf"], m["chainrhsbdf"],
                    m["chainnew"] / m["chainbdf"]);
    if (m.count("jobs1new") && m.count("jobs2new")) {
        std::printf("full modal TM set (25 V x 3 runs), new: jobs 1 %.1f s, jobs 2 %.1f s wall (goal < 10 s), speed-up %.2f (goal >= 1.8)",
                    m["jobs1new"], m["jobs2new"], m["jobs1new"] / m["jobs2new"]);
        if (m.count("jobs2old")) std::printf("; old jobs 2 %.1f s, old/new %.2f", m["jobs2old"], m["jobs2old"] / m["jobs2new"]);
        std::printf("\n");
    }
    if (m.count("jobs1bdf") && m.count("jobs2bdf") && m.count("jobs2new"))
        std::printf("full modal TM set, BDF steps: jobs 1 %.1f s, jobs 2 %.1f s wall, speed-up %.2f; free/BDF at jobs 2 %.2f\n",
                    m["jobs1bdf"], m["jobs2bdf"], m["jobs1bdf"] / m["jobs2bdf"], m["jobs2new"] / m["jobs2bdf"]);
    benchmark::Shutdown();
    return 0;
}

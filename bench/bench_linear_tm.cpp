// The linear method of the TM (identify::TmMethod::Linear) against the pulse method, in one run, on this machine:
//   * one point (the reference propeller at V = 142 m/s, pitch_075 = 41 deg, the identification's defaults): CPU
//     seconds of identifyPoint by each method, one core, for modal blades with 3 and 6 modes and chain blades of 12
//     segments (the chain with a 12-width record, as its regression test: a 50-width pulse costs minutes);
//   * a full modal TM set (3 modes, 25 speeds 0.2..1.4 V_D, windmilling trim) by each method, 2 jobs, wall seconds;
// and the ratios pulse / linear. The TMs agree within 5.5e-4 of each column's maximum (tests/test_tm_regression.cpp).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "bench_common.hpp"
#include "whirl/identify/sweep.hpp"

using namespace whirl;

namespace {
using whirl::bench::reference;
std::map<std::string, double>& seconds() { return whirl::bench::results(); }
const char* kModel[3] = {"modal3", "modal6", "chain12"};

identify::IdentifySettings settings(int model, bool linear) {
    identify::IdentifySettings s;
    s.threads = 1;
    s.method = linear ? identify::TmMethod::Linear : identify::TmMethod::Pulse;
    if (model < 2) {
        s.sim.blades = sim::BladeModel::Modal;
        s.sim.n_modes = model == 0 ? 3 : 6;
    } else {
        s.sim.blades = sim::BladeModel::Chain;
        s.sim.n_segments = 12;
        s.pulse.record_widths = 12;
    }
    return s;
}

// args: model (0 modal3, 1 modal6, 2 chain12), method (0 pulse, 1 linear)
void BM_Point(benchmark::State& st) {
    const int model = static_cast<int>(st.range(0));
    const bool linear = st.range(1) != 0;
    const identify::IdentifySettings s = settings(model, linear);
    double cpu = 0;
    int n = 0;
    for (auto _ : st) {
        const std::clock_t c0 = std::clock();
        const identify::PointTM p = identify::identifyPoint(reference(), s, 142.0, 41 * kDegToRad);
        benchmark::DoNotOptimize(p.H.data());
        cpu += double(std::clock() - c0) / CLOCKS_PER_SEC;
        ++n;
    }
    st.counters["cpu_s"] = cpu / n;
    seconds()[std::string(kModel[model]) + (linear ? "linear" : "pulse")] = cpu / n;
}

// args: method (0 pulse, 1 linear)
void BM_FullModalTmSet(benchmark::State& st) {
    const bool linear = st.range(0) != 0;
    const identify::ConfigSpec c = whirl::bench::windmillTmSet("bench_linear", settings(0, linear));
    seconds()[linear ? "setlinear" : "setpulse"] = whirl::bench::timeSweep(st, c, 2, std::string("whirl-bench-linear-") + (linear ? "l" : "p"));
}
}  // namespace

BENCHMARK(BM_Point)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_FullModalTmSet)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    auto& m = seconds();
    for (const char* k : kModel)
        if (m.count(std::string(k) + "pulse") && m.count(std::string(k) + "linear")) {
            const double p = m[std::string(k) + "pulse"], l = m[std::string(k) + "linear"];
            std::printf("one point, %s: pulse %.3f s CPU, linear %.3f s CPU, pulse/linear %.1f\n", k, p, l, p / l);
        }
    if (m.count("setpulse") && m.count("setlinear"))
        std::printf("full modal TM set (25 V, windmilling trim), 2 jobs: pulse %.1f s, linear %.1f s wall, pulse/linear %.1f\n",
                    m["setpulse"], m["setlinear"], m["setpulse"] / m["setlinear"]);
    benchmark::Shutdown();
    return 0;
}

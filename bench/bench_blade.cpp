// Blade FE benchmarks: assembly and modal analysis of the reference blade (25 elements).
#include <benchmark/benchmark.h>

#include "whirl/propeller/model_file.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/blade_mesh.hpp"

using namespace whirl::propeller;
using namespace whirl::sim;

static const PropellerDefinition& reference() {
    static const PropellerDefinition p = loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}

static void BM_AssembleBlade(benchmark::State& st) {
    const auto& p = reference();
    for (auto _ : st) {
        BeamModel beam(discretiseBlade(p.blade, p.collectiveFor(p.nominal_pitch_075)));
        benchmark::DoNotOptimize(beam.mass().data());
    }
}
BENCHMARK(BM_AssembleBlade)->Unit(benchmark::kMillisecond);

static void BM_ModalAnalysis(benchmark::State& st) {
    const auto& p = reference();
    BeamModel beam(discretiseBlade(p.blade, p.collectiveFor(p.nominal_pitch_075)));
    for (auto _ : st) benchmark::DoNotOptimize(analyseModes(beam, p.omega, 6, 0.005));
}
BENCHMARK(BM_ModalAnalysis)->Unit(benchmark::kMillisecond);

static void BM_RealModes(benchmark::State& st) {
    const auto& p = reference();
    BeamModel beam(discretiseBlade(p.blade, p.collectiveFor(p.nominal_pitch_075)));
    for (auto _ : st) benchmark::DoNotOptimize(realModes(beam, p.omega, 6));
}
BENCHMARK(BM_RealModes)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

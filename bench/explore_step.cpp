// Exploration (not a test): the integrator step policy and accuracy against the TM. For modal blades (3 and 6
// modes) at V = 142 m/s, pitch_075 = 41 deg, the default pulse: one theta pulse run per setting (CPU seconds,
// steps, rejected steps, realizations) and the identified TM's largest deviation from the capped-step TM at
// accuracy 1e-6 (the settings before free stepping), per column, relative to the column maximum, 0..30 Hz.
//   explore_step [n_modes ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "whirl/identify/identify.hpp"
#include "whirl/propeller/model_file.hpp"

using namespace whirl;

int main(int argc, char** argv) {
    const propeller::PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    const double V = 142.0, pitch = 41 * kDegToRad;
    std::vector<int> modes;
    for (int a = 1; a < argc; ++a) modes.push_back(std::atoi(argv[a]));
    if (modes.empty()) modes = {3, 6};
    struct Setting {
        sim::StepPolicy step;
        double accuracy;
    };
    const std::vector<Setting> settings = {{sim::StepPolicy::Capped, 1e-6}, {sim::StepPolicy::Free, 1e-3}, {sim::StepPolicy::Free, 1e-4}, {sim::StepPolicy::Free, 1e-5},
                                           {sim::StepPolicy::Free, 1e-6},   {sim::StepPolicy::Free, 1e-7},
                                           {sim::StepPolicy::Free, 1e-8}};
    for (int n : modes) {
        identify::PointTM base;
        for (const Setting& st : settings) {
            identify::IdentifySettings is;
            is.sim.blades = sim::BladeModel::Modal;
            is.sim.n_modes = n;
            is.sim.step = st.step;
            is.sim.accuracy = st.accuracy;
            is.threads = 1;
            sim::SimSettings ss = is.sim;
            ss.v = V;
            ss.pitch_075 = pitch;
            ss.threads = 1;
            sim::PropellerSimulation sim(p, ss);
            sim.solveSteady();
            const identify::PulseSettings& ps = is.pulse;
            sim::SimulationStats stats, ref_stats;
            const std::clock_t c0 = std::clock();
            sim.simulate(identify::pulseMotion(ps, 4, ps.amplitude), ps.record(), ps.dt(), 0.5 * ps.dt(), &stats);
            const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
            const std::clock_t c1 = std::clock();
            sim.simulate(sim::HubMotion::none(), ps.record(), ps.dt(), 0.5 * ps.dt(), &ref_stats);
            const double cpu_ref = double(std::clock() - c1) / CLOCKS_PER_SEC;
            const identify::PointTM tm = identify::identifyPoint(p, is, V, pitch);
            if (st.step == sim::StepPolicy::Capped) base = tm;
            std::printf("modes %d, %s, accuracy %.0e: pulse run %.3f s CPU (%.1fx real time), %ld steps, %ld rejected, %ld "
                        "realizations; reference run %.3f s CPU, %ld steps; TM vs capped 1e-6: y %.2e, theta %.2e\n",
                        n, sim::toString(st.step), st.accuracy, cpu, ps.record() / cpu, stats.steps, stats.attempts - stats.steps,
                        stats.realizations, cpu_ref, ref_stats.steps, tmColumnDeviation(tm, base, 1), tmColumnDeviation(tm, base, 4));
            if (st.step == sim::StepPolicy::Free && st.accuracy == 1e-4) {  // the steady loads for the reference run
                identify::IdentifySettings nr = is;
                nr.reference_run = false;
                const std::clock_t c2 = std::clock();
                const identify::PointTM t2 = identify::identifyPoint(p, nr, V, pitch);
                std::printf("modes %d, free, accuracy 1e-4, steady loads instead of the reference run: TM vs capped 1e-6: y %.2e, "
                            "theta %.2e; vs with the reference run: y %.2e, theta %.2e (%.2f s CPU)\n",
                            n, tmColumnDeviation(t2, base, 1), tmColumnDeviation(t2, base, 4), tmColumnDeviation(t2, tm, 1),
                            tmColumnDeviation(t2, tm, 4), double(std::clock() - c2) / CLOCKS_PER_SEC);
            }
            std::fflush(stdout);
        }
    }
    return 0;
}

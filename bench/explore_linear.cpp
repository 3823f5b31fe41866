// Exploration (not a test): the pulse TM converging to the linear TM. For the reference propeller at V = 142 m/s,
// pitch_075 = 41 deg (modal blades, 3 modes, unless n_modes is given; 0 = rigid), the TM of the linear method
// (identify::TmMethod::Linear) against pulse TMs with finer sampling, smaller amplitude, tighter accuracy and a longer
// record: per setting the largest deviation per column (y, theta) relative to the column maximum, 0..30 Hz, and the
// CPU seconds of each method.
//   explore_linear [n_modes]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "whirl/identify/identify.hpp"
#include "whirl/propeller/model_file.hpp"

using namespace whirl;

namespace {
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
}  // namespace

int main(int argc, char** argv) {
    const propeller::PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    const double V = 142.0, pitch = 41 * kDegToRad;
    const int modes = argc > 1 ? std::atoi(argv[1]) : 3;
    identify::IdentifySettings base;
    base.sim.blades = modes > 0 ? sim::BladeModel::Modal : sim::BladeModel::Rigid;
    base.sim.n_modes = modes;
    base.threads = 1;
    struct Setting {
        const char* what;
        int samples_per_width;
        double amplitude, accuracy;
        int widths;
    };
    const std::vector<Setting> settings = {
        {"default", 50, 5e-4, 1e-4, 50},          {"accuracy 1e-7", 50, 5e-4, 1e-7, 50},
        {"amplitude 1e-4, acc 1e-7", 50, 1e-4, 1e-7, 50}, {"100 / width, acc 1e-7", 100, 5e-4, 1e-7, 50},
        {"200 / width, acc 1e-7", 200, 5e-4, 1e-7, 50},   {"400 / width, acc 1e-7", 400, 5e-4, 1e-7, 50},
        {"400 / width, amp 1e-4, acc 1e-8", 400, 1e-4, 1e-8, 50}};
    for (const Setting& s : settings) {
        identify::IdentifySettings set = base;
        set.pulse.samples_per_width = s.samples_per_width;
        set.pulse.amplitude = s.amplitude;
        set.pulse.record_widths = s.widths;
        set.sim.accuracy = s.accuracy;
        double c0 = cpu();
        const identify::PointTM pulse = identify::identifyPoint(p, set, V, pitch);
        const double tp = cpu() - c0;
        set.method = identify::TmMethod::Linear;
        c0 = cpu();
        const identify::PointTM lin = identify::identifyPoint(p, set, V, pitch);
        const double tl = cpu() - c0;
        std::printf("%-34s pulse vs linear: y %.3e  theta %.3e   (CPU s: pulse %.3f, linear %.3f; end residual %.1e)\n", s.what,
                    tmColumnDeviation(pulse, lin, 1), tmColumnDeviation(pulse, lin, 4), tp, tl, pulse.end_residual);
        std::fflush(stdout);
    }
    return 0;
}

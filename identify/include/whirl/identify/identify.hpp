// Transfer-matrix identification from pulse responses (thesis §2.3.2, §3.2; SPEC §2, §4):
// trim (or a fixed pitch), one unperturbed reference run and one pulse run per excited hub DOF;
// dF = F_pulse - F_reference sample by sample; H_ij(f) = FFT(dF_i) / FFT(x_j) on [0, f_max] (FFTW).
// For an axisymmetric rotor in axial flow, the z and psi columns follow from y and theta by a 90 deg
// turn about x (thesis §2.3.2); `all_dofs` excites all six instead and reports the mirror error.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "whirl/sim/propeller_sim.hpp"
#include "whirl/sim/trim.hpp"

namespace whirl::identify {

enum class PulseShape {
    RaisedCosine,  // x = A (1 - cos(2 pi t / T)) / 2 on [0, T], T = 1/f_max: spectrum >= half its DC value up to
                   // f_max (SPEC §4); its acceleration jumps at the edges
    Gaussian       // x = A exp(-(t - 7 s)^2 / (2 s^2)), s = sqrt(2 ln 2) / (2 pi f_max): spectrum exactly half its DC
                   // value at f_max; smooth, no aliasing (starts 7 s early: x(0)/A = 2e-11, the hub is at rest to
                   // round-off; a start at 4 s leaves x'(0) that spoils H below 5 Hz by up to 100 %)
};
const char* toString(PulseShape s);
PulseShape parsePulseShape(const std::string& s);  // "raised_cosine" | "gaussian"; throws whirl::Error

// The thesis (Table 3.3) integrates with 402 fixed time steps per pulse width. Whirl's RK-Merson is adaptive
// (error-controlled at SimSettings::accuracy, free stepping: sim::StepPolicy), and the responses are sampled (for
// the FFT) at the cell midpoints of the grid width / samples_per_width. 50 samples per width change H by ~1e-4
// relative against 402 (tests/test_identify_quality.cpp).
struct PulseSettings {
    PulseShape shape = PulseShape::RaisedCosine;
    double f_max = 30.0;          // Hz, band covered by the TM (thesis Table 3.3)
    double amplitude = 5e-4;      // m or rad
    int samples_per_width = 50;   // output samples per pulse width (the capped step policy: also the largest step)
    int record_widths = 50;       // record length in pulse widths (thesis Table 3.3)
    // the pulse's time scale: the raised cosine's width 1/f_max (the Gaussian is also sampled on this grid)
    double width() const { return 1.0 / f_max; }
    double dt() const { return width() / samples_per_width; }
    int samples() const { return samples_per_width * record_widths + 1; }
    double record() const { return dt() * (samples() - 1); }
};

// The identification's default simulation settings: sim::SimSettings with accuracy 1e-4 (free stepping). Against
// the step capped at the sample interval at accuracy 1e-6 (Whirl's integration before free stepping) the TM moves
// by < 1e-5 of each column's maximum below 30 Hz (tests/test_tm_regression.cpp) at a fraction of the cost
// (bench/bench_identify.cpp, README "Performance").
// Chain blades integrate their joint angles unscaled (modal and lag states are scaled by eta_unit, alpha_unit), so
// the identification runs them at min(accuracy, 1e-8): at 1e-4 their TM moves by 4 %, at 1e-6 by 1.9e-4 of the
// column maximum (tests/test_tm_regression.cpp); their steps are limited by stability, not accuracy, so 1e-8 costs
// about what 1e-6 does. With StepPolicy::Bdf the chain's joint angles and speeds are scaled like the modal states
// (sim::StepPolicy), so chain blades there keep the accuracy as given.
sim::SimSettings identificationSimDefaults();
double identificationAccuracy(const sim::SimSettings& s);  // the accuracy identifyPoint integrates at

struct IdentifySettings {
    sim::SimSettings sim = identificationSimDefaults();  // blade model, modes, rho, accuracy (v and pitch set per point)
    PulseSettings pulse;
    bool axial = false;          // also identify the x and phi columns
    bool all_dofs = false;       // excite all six DOFs (no mirroring) and report the mirror error
    bool linearity = false;      // repeat the theta pulse at half amplitude and report the H change
    // subtract a simulated run without pulse from the pulse runs; false: subtract the steady loads instead (one run
    // fewer per point; the TM changes by < 5e-7 of each column's maximum, bench/explore_step). Chain blades always
    // have the reference run (not measured for them).
    bool reference_run = false;
    int threads = 0;             // simulation runs (reference, pulses) in parallel (0 = all cores); results
                                 // do not depend on it
};

// The hub motion of a pulse of the given shape in DOF `dof` (0..5).
sim::HubMotion pulseMotion(const PulseSettings& ps, int dof, double amplitude);

struct PointTM {
    double v = 0, pitch_075 = 0;
    bool trim_converged = true;                // the trim's pitch search converged (true: no trim, pitch given)
    sim::SteadyState steady;
    sim::BladeStability blade_alone;           // the isolated blade at this operating point (modal blades)
    std::vector<double> freq;                  // Hz
    std::vector<std::complex<double>> H;       // [nf][6][6]
    std::array<bool, 6> identified{};          // columns obtained (directly or by mirroring)
    double linearity = -1;                     // relative change of H(:, theta) at half amplitude (-1: not run)
    double end_residual = 0;                   // largest |dF| in the last pulse width / its peak
    double mirror_error = -1;                  // |H_z - Q H_y| / |H_y| and psi vs theta (-1: not run)
    // |H(0)[:, theta] - K_qs| / |K_qs|: the zero-frequency bin of the theta column against the quasi-static
    // tilt stiffness K_qs (PropellerSimulation::calcFrozenStaticLoads, central difference at +-amplitude), for
    // rigid quasi-steady blades in air, where the two must agree (warned above 2 %). Not computed (-1) for
    // elastic blades: in the rotating frame a static tilt forces them at 1/rev, close to their first flap
    // mode (1.5P), so their zero-frequency response is dynamic, not quasi-static.
    double low_frequency_error = -1;
    double polar_compensation = 0;             // kg m^2, m_scale polar-inertia compensation added to H (gyroscopic)
    const std::complex<double>& at(std::size_t f, int i, int j) const { return H[(f * 6 + i) * 6 + j]; }
};

// Identify at speed v and blade pitch pitch_075 (rad; the caller trims first when a trim law is used).
PointTM identifyPoint(const sim::PropellerDefinition& prop, const IdentifySettings& set, double v, double pitch_075);

// H(f) = FFT(y) / FFT(x) at the FFT bins f_k = k / (N dt) <= f_max (FFTW, real-to-complex).
std::vector<std::complex<double>> transferFunction(const std::vector<double>& y, const std::vector<double>& x, double dt,
                                                   double f_max, std::vector<double>* freq = nullptr);

// 6x6 matrix turning the response to a y (theta) excitation into the response to z (psi): the 90 deg
// rotation about x applied to translations and rotations alike.
std::array<std::array<double, 6>, 6> quarterTurnX();

}  // namespace whirl::identify

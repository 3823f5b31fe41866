// Frequencies and damping ratios of the free response of a linear system, fitted on several signals at
// once: the matrix-pencil method (Hua & Sarkar, IEEE Trans. ASSP 38(5), 1990; a least-squares Prony
// fit with SVD truncation), which models every signal as a sum of the same complex exponentials
//     y_c(t_n) = sum_k Re(A_ck e^{s_k t_n}),   t_n = n dt,   s_k = sigma_k + i omega_k.
// Plain interface (no Eigen types): used by the time-domain validation of the whirl modes (pylon_sim.hpp).
//
// Steps:
//  1. optional low-pass (linear-phase FIR, Kaiser-windowed sinc) applied as a "valid" convolution,
//     y'_n = sum_j h_j y_{n+j} (no edge transients): a sum of exponentials stays a sum of the SAME
//     exponentials, only the amplitudes change (by H(z_k) = sum_j h_j z_k^j, which is divided out again),
//     so the filter rejects content above the pass band (e.g. the blade passage 5/rev) without biasing
//     the poles;
//  2. optional decimation (every D-th filtered sample): conditions the pencil for modes far below Nyquist;
//  3. the signals' Hankel matrices (pencil parameter L) stacked, SVD, the `order` dominant right singular
//     vectors kept (SVD truncation), shift invariance solved in least squares -> z_k, s_k = ln(z_k)/(D dt);
//  4. complex amplitudes per signal by linear least squares on the Vandermonde matrix.
// Exact (to round-off) for noise-free sums of at most `order` exponentials.
#pragma once

#include <complex>
#include <vector>

namespace whirl::sim {

struct ModalFitSettings {
    int order = 0;               // complex exponentials kept (2 per oscillatory mode, 1 per real pole); 0: automatic
    double sv_tolerance = 1e-7;  // automatic order: singular values above sv_tolerance x the largest, rounded up
                                 // to an even count
    int max_order = 40;          // cap of the automatic order
    double pencil_fraction = 0.4;  // pencil parameter L = pencil_fraction x (samples fitted); N/3..N/2 is best
    double pass_hz = 0;          // low-pass: pass band [0, pass_hz] (0: no filter)
    double stop_hz = 0;          // low-pass: stop band from stop_hz (> pass_hz); the transition sets the length
    double attenuation_db = 120; // low-pass: stop-band attenuation (Kaiser window)
    int decimate = 1;            // keep every decimate-th (filtered) sample; needs fs / (2 decimate) > stop_hz
};

struct FittedMode {
    double f_hz = 0;       // omega / 2 pi (>= 0; 0 for a real pole)
    double zeta = 0;       // damping ratio -sigma / |s| (negative: growing)
    double sigma = 0;      // Re s (1/s)
    double omega = 0;      // Im s (rad/s), >= 0
    // per signal: the mode's part of the signal is Re(amplitude e^{s t}), t from the first sample
    std::vector<std::complex<double>> amplitude;
    double norm = 0;       // sqrt(sum_c |amplitude_c|^2)
};

struct ModalFitResult {
    std::vector<FittedMode> modes;          // one per conjugate pair (omega >= 0), increasing frequency
    std::vector<double> singular_values;    // of the stacked Hankel matrix, decreasing
    int order = 0;                          // exponentials kept
    int filter_length = 1;                  // FIR taps (1: no filter)
    int samples_fitted = 0;                 // per signal, after filtering and decimation
    double dt_fitted = 0;                   // s
    double residual = 0;                    // rms(fit - filtered signals) / rms(filtered signals)
};

// signals: equal-length sample vectors at interval dt (s). Throws whirl::Error on bad input (too few
// samples for the filter, pencil and order; decimation beyond the low-pass; ...).
ModalFitResult fitDampedModes(const std::vector<std::vector<double>>& signals, double dt, const ModalFitSettings& s = {});

// The low-pass FIR used by fitDampedModes (odd length, symmetric, unit DC gain): Kaiser-windowed sinc
// with cut-off (pass_hz + stop_hz)/2 at sampling interval dt. Exposed for tests.
std::vector<double> lowpassFir(double pass_hz, double stop_hz, double attenuation_db, double dt);

}  // namespace whirl::sim

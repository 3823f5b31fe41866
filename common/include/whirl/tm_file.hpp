// Transfer-matrix (TM) files: the HDF5 format shared by the identification writer (identify/) and the
// flutter reader (flutter/, app/). One file per configuration (propeller + blade variant + trim).
//
// Layout, all in SI; DOFs in frame P, the loads hub-fixed (in the carrier's axes, P moved and turned with the
// hub: conventions.hpp "The frame of the identified hub loads", the one statement of it):
//   /V        [nV]            airspeeds, m/s, strictly increasing, >= 0
//   /freq     [nf]            frequencies, Hz, strictly increasing, >= 0
//   /H_re     [nV][nf][6][6]  real part of H_ij = dF_i / dX_j (loads by the propeller on the hub node,
//   /H_im     [nV][nf][6][6]  imaginary part   DOF order [x,y,z,phi,theta,psi], loads [Fx,...,Mz])
//   /trim/{pitch_075, thrust, torque, power, converged}   [nV] per-V trim results (optional, NaN = none); the
//                             steady thrust and torque give the flutter equation's steady-load term (model
//                             key steady_loads: M0_x = -rotationSign * torque)
//   /quality/{linearity, end_residual, mirror_error, low_frequency_error, periodic_remainder, linear_deviation}
//     [nV] (optional, NaN = not run)
//   root attributes: format = "whirl-tm", format_version, frame, units, dof_order, load_order, load_sign,
//     rotation, omega_rad_s, rho_kg_m3, blade_variant, k_scale, m_scale, n_modes, trim_law, pulse_shape,
//     pulse_amplitude, pulse_width_s, pulse_samples_per_width, pulse_record_widths, f_max_hz,
//     mass_removed, gyroscopic_included, mask, operations (one per line, in the order applied), inputs,
//     model_file, model_text, model_hash, whirl_version, H_checksum (FNV-1a of H_re and H_im bytes),
//     checksum (FNV-1a of everything a flutter result depends on: V, freq, H, rho_kg_m3, omega_rad_s,
//     mass_removed, gyroscopic_included, frame, units, rotation, mask, dof_order, load_order, load_sign; see
//     dataChecksum), trim_checksum (FNV-1a of the trim datasets pitch_075, thrust, torque, power, converged).
// Attributes are range-checked on writing and reading (validateAttributes: rho >= 0 (0: vacuum), omega > 0, k_scale > 0,
// m_scale > 0, units SI | t-mm-s, mask none | mask1..3, ...). Format 2 (written now) must carry H_checksum,
// checksum and trim_checksum: a file without one is rejected. Format 1 (older) files are still read as they
// were documented: their checksum (without dof_order, load_order, load_sign) and trim_checksum are verified
// when present; a format-1 file written before the `checksum` attribute existed has only its H_checksum
// verified, and checksum_scope says so ("H").
// Writing is atomic (PATH.tmp.PID, then rename): a reader never sees a half-written file. Reading
// validates everything and rejects a file Whirl did not write, a truncated or altered one, with a
// whirl::Error naming the file and what is wrong.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace whirl::tm {

inline constexpr const char* kFormat = "whirl-tm";
inline constexpr int kFormatVersion = 2;  // 2: checksum and trim_checksum required, checksum covers the orders and sign
// the prefix of an entry of `operations` that records a warning about the inputs (written by the identification,
// repeated by the flutter loader among its input warnings)
inline constexpr const char* kInputWarning = "input warning: ";

struct TransferMatrixSet {
    // ---- data ----
    std::vector<double> V;                   // m/s
    std::vector<double> freq;                // Hz
    std::vector<std::complex<double>> H;     // [nV][nf][6][6], row-major (i = load, j = DOF)

    // per-V trim results (empty or nV values; NaN where not available)
    std::vector<double> trim_pitch_075;  // rad, blade angle at 0.75 R
    std::vector<double> trim_thrust;     // N (along +x_P, i.e. pulling forward)
    std::vector<double> trim_torque;     // N m (shaft torque absorbed by the propeller)
    std::vector<double> trim_power;      // W
    std::vector<double> trim_converged;  // 1 / 0
    // the isolated blade at the trim (modal blades; sim::bladeAloneStability): largest real part of its
    // eigenvalues (1/s; > 0: the blade is unstable on its own, independent of whirl) and that root's frequency
    std::vector<double> trim_blade_max_real;  // 1/s
    std::vector<double> trim_blade_freq;      // Hz
    // per-V quality metrics (empty or nV values; NaN = not computed)
    std::vector<double> quality_linearity;            // relative H change at a second amplitude
    std::vector<double> quality_end_residual;         // response left at the end / its peak
    std::vector<double> quality_mirror_error;         // mirrored vs identified DOFs, relative
    std::vector<double> quality_low_frequency_error;  // low-frequency limit vs quasi-static, relative
    std::vector<double> quality_periodic_remainder;   // linear method: response at w + k Omega, k != 0, relative
    std::vector<double> quality_linear_deviation;     // pulse method cross-checked: |H_pulse - H_linear|, relative

    // ---- attributes ----
    std::string frame = "P";                       // conventions.hpp kFrameP ("P" or a description of P)
    std::string units = "SI";                      // "SI" (kg, m, s, N, rad) or "t-mm-s" after a unit op
    std::string dof_order = "x,y,z,phi,theta,psi";
    std::string load_order = "Fx,Fy,Fz,Mx,My,Mz";
    std::string load_sign = "loads by the propeller on the hub node, moments about the hub centre";
    std::string rotation = "minus_x";              // rotation sense (conventions.hpp): minus_x | plus_x
    double omega = 0.0;                            // rad/s
    double rho = 0.0;                              // kg/m^3
    std::string blade_variant = "rigid";           // rigid | modal | chain
    double k_scale = 1.0, m_scale = 1.0;
    int n_modes = 0;                               // blade modes in the model (0 = rigid)
    std::string trim_law;                          // windmill | power | tq | fixed pitch ...
    std::string pulse_shape = "raised_cosine";
    double pulse_amplitude = 0.0;                  // m or rad
    double pulse_width = 0.0;                      // s
    double pulse_samples_per_width = 0.0;
    double pulse_record_widths = 0.0;
    double f_max = 0.0;                            // Hz
    bool mass_removed = false;                     // propeller mass eliminated (Eq. 4.2-4.3)
    bool gyroscopic_included = true;               // gyroscopic terms of the modelled inertia are in H
    std::string mask = "none";                     // none | mask1 | mask2 | mask3
    std::vector<std::string> operations;           // post-processing applied, in order (provenance)
    std::string inputs;                            // canonical text of the inputs that made H (identify/tm_set.hpp)
    std::string model_file, model_text, model_hash;
    std::string whirl_version;                     // set by writeTmFile when empty
    // what the file's checksum verified on reading: "all" (the `checksum` attribute: see dataChecksum) or "H"
    // (an older file with only H_checksum; its attributes are not protected); "" for a set not read from a file
    std::string checksum_scope;
    // whether the trim datasets (pitch, thrust, torque, power, converged; the steady-load term of the flutter
    // equation uses the torque) were verified by the file's `trim_checksum` (files written before it: false)
    bool trim_checksum_verified = false;

    std::size_t nV() const { return V.size(); }
    std::size_t nf() const { return freq.size(); }
    std::size_t index(std::size_t iv, std::size_t jf, int i, int j) const { return ((iv * freq.size() + jf) * 6 + i) * 6 + j; }
    std::complex<double>& at(std::size_t iv, std::size_t jf, int i, int j) { return H[index(iv, jf, i, j)]; }
    const std::complex<double>& at(std::size_t iv, std::size_t jf, int i, int j) const { return H[index(iv, jf, i, j)]; }
    void resize(std::size_t nv, std::size_t nfreq);  // V, freq and H (zeros)
    // Throws whirl::Error (prefixed with `who`) when sizes, ordering or values are inconsistent.
    void validate(const std::string& who) const;
    // Throws whirl::Error (prefixed with `who`) when an attribute is out of its range: rho finite and >= 0 (0: a
    // vacuum TM), omega finite and > 0, k_scale and m_scale finite and > 0, n_modes >= 0, f_max and the pulse parameters finite and
    // >= 0, units SI | t-mm-s, mask none | mask1 | mask2 | mask3, blade_variant rigid | modal | chain, frame
    // not empty. writeTmFile and readTmFile call it, the identification before its first simulation.
    void validateAttributes(const std::string& who) const;
};

// FNV-1a checksum of H (the H_checksum attribute).
std::string hChecksum(const std::vector<std::complex<double>>& H);
// FNV-1a checksum of what a flutter result depends on (the `checksum` attribute): the bytes of V, freq,
// H_re, H_im, rho, omega, mass_removed and gyroscopic_included (as 1/0 doubles), then frame, units,
// rotation and mask (each with its length), from format 2 on then dof_order, load_order and load_sign.
std::string dataChecksum(const TransferMatrixSet& tm, int format_version = kFormatVersion);

// Write atomically; throws whirl::Error naming the file on failure. Sets whirl_version when empty and
// model_hash from model_text when model_hash is empty.
void writeTmFile(const std::string& path, const TransferMatrixSet& tm);

// Read and validate; throws whirl::Error "PATH: ..." for a missing, non-HDF5, truncated, foreign
// (no format = whirl-tm), newer-format, inconsistent, out-of-range (validateAttributes) or corrupted
// (H_checksum, checksum) file.
// A damaged file cannot crash the reading process: the file is read from one image of its bytes, first in a
// child process (common/src/hdf5_lock.hpp).
TransferMatrixSet readTmFile(const std::string& path);

// Whether `path` is an HDF5 file with the attribute format = "whirl-tm" (a TM file Whirl wrote; outputs may
// replace it, io.hpp checkOutputFile). False for any other or unreadable file.
bool isTmFile(const std::string& path);

}  // namespace whirl::tm

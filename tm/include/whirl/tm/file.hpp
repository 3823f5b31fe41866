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
// The one declaration of the datasets and attributes, their order, their rules and what each checksum covers is
// TransferMatrixSet::members (set.hpp); the writer and the reader are generated from it.
// Attributes are range-checked on writing and reading (validateAttributes: rho >= 0 (0: vacuum), omega > 0, k_scale > 0,
// m_scale > 0, units SI | t-mm-s, mask none | mask1..3, ...). Format 2 (written now) must carry H_checksum,
// checksum and trim_checksum: a file without one is rejected. Format 1 (older) files are still read as they
// were documented: their checksum (without dof_order, load_order, load_sign) and trim_checksum are verified
// when present; a format-1 file written before the `checksum` attribute existed has only its H_checksum
// verified, and checksum_scope says so ("H").
// Writing is atomic (a temporary file, then rename): a reader never sees a half-written file. Reading
// validates everything and rejects a file Whirl did not write, a truncated or altered one, with a
// whirl::Error naming the file and what is wrong.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "whirl/tm/set.hpp"

namespace whirl::tm {

inline constexpr const char* kFormat = "whirl-tm";
inline constexpr int kFormatVersion = 2;  // 2: checksum and trim_checksum required, checksum covers the orders and sign

// FNV-1a checksum of H (the H_checksum attribute).
std::string hChecksum(const std::vector<std::complex<double>>& H);
// FNV-1a checksum of what a flutter result depends on (the `checksum` attribute): the bytes of V, freq,
// H_re, H_im, rho, omega, mass_removed and gyroscopic_included (as 1/0 doubles), then frame, units,
// rotation and mask (each with its length), from format 2 on then dof_order, load_order and load_sign (the members
// with a place in `checksum`, set.hpp, in the order of their places).
std::string dataChecksum(const TransferMatrixSet& tm, int format_version = kFormatVersion);

// Write atomically; throws whirl::Error naming the file on failure. Sets whirl_version when empty and
// model_hash from model_text when model_hash is empty.
void writeTmFile(const std::string& path, const TransferMatrixSet& tm);

// Read and validate; throws whirl::Error "PATH: ..." for a missing, non-HDF5, truncated, foreign
// (no format = whirl-tm), newer-format, inconsistent, out-of-range (validateAttributes) or corrupted
// (H_checksum, checksum) file.
// A damaged file cannot crash the reading process: the file is read from one image of its bytes, first in a
// child process (whirl/hdf5_layer.hpp).
TransferMatrixSet readTmFile(const std::string& path);

// Whether `path` is an HDF5 file with the attribute format = "whirl-tm" (a TM file Whirl wrote; outputs may
// replace it, io.hpp checkOutputFile). False for any other or unreadable file.
bool isTmFile(const std::string& path);

}  // namespace whirl::tm

// Post-processing of transfer-matrix sets (thesis §4.1, Appendix A.2; SPEC §5). Every operation appends a
// line to tm.operations (provenance) and updates the matching attributes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "whirl/tm_file.hpp"

namespace whirl::identify {

using Mat6 = std::array<std::array<double, 6>, 6>;

// Eq. 4.2-4.3: H -= diag(m, m, m, Ip, It, It) omega^2; DOFs x and phi are skipped unless `axial` (they
// were not identified otherwise, and a negative mass would be added there).
void removeMass(tm::TransferMatrixSet& tm, double m, double Ip, double It, bool axial);
// The propeller's mass, polar and transverse inertia about the hub (kg, kg m^2) from the TM file's embedded
// model (with its k_scale / m_scale, at its first trim pitch); `who` names the file in errors.
void propellerMassOf(const tm::TransferMatrixSet& tm, const std::string& who, double& m, double& Ip, double& It);
// removeMass with propellerMassOf.
void removePropellerMass(tm::TransferMatrixSet& tm, const std::string& who, bool axial);

// Eq. 4.5-4.6: kg-m-s <-> t-mm-s. Forces N = t mm/s^2 unchanged, moments N m -> N mm (x1000),
// translations m -> mm (x1000), rotations rad; so H_ij scales by (load factor) / (DOF factor).
void convertUnits(tm::TransferMatrixSet& tm, const std::string& to);  // "t-mm-s" or "SI"

// H' = T H T^T with T = blockdiag(R, R), R the rotation from P to the target axes (rows = new axes in P).
void rotateAxes(tm::TransferMatrixSet& tm, const std::array<std::array<double, 3>, 3>& R, const std::string& what);
// Eq. 4.7-4.8: x and y turned by 180 deg (rotation about z by 180 deg).
void turnXY180(tm::TransferMatrixSet& tm);

// Opposite rotation sense: the opposite-sense propeller is the mirror image of this one (through the x-y
// plane of P), so H' = S H S with S = diag(1, 1, -1, -1, -1, 1) (polar vs axial vectors). This equals
// thesis Eq. A.2 on the lateral block (y, z, theta, psi) but, unlike A.2, flips the signs of the
// thrust/torque couplings H_x,phi and H_phi,x (the torque vector turns with the rotation sense).
void flipRotationSense(tm::TransferMatrixSet& tm);
Mat6 rotationFlipSigns();  // element-wise signs S_i S_j
Mat6 thesisA2Signs();      // thesis Eq. A.2, for comparison

// §4.1.4 masks: 1 zero all rows/columns of DOFs x and phi; 2 keep only F_x,x there; 3 zero only the
// couplings of x/phi with the lateral DOFs (keep F_xx, F_x,phi, M_x,x, M_x,phi).
void applyMask(tm::TransferMatrixSet& tm, int mask);

// §3.1.3 / §4.1.2: TMs at new speeds: linear in V per frequency, with a zero TM at V = 0; below the first
// identified speed V_min optionally the V_min TM scaled by (V / V_min)^2 instead of the line to zero.
// Speeds above the last one are an error unless `extrapolate`.
tm::TransferMatrixSet interpolateV(const tm::TransferMatrixSet& tm, const std::vector<double>& V, bool quadratic_below,
                                   bool extrapolate = false);

}  // namespace whirl::identify

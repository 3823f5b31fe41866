// Post-processing of transfer-matrix sets (thesis §4.1, Appendix A.2), below both identify/ and flutter/:
// `whirl tm` and the flutter model loader run these same functions. No Simbody: the propeller mass for removeMass is
// given by the caller (identify/tm_ops.hpp computes it from the embedded model). Every operation on a set
// appends a line to tm.operations (provenance) and updates the matching attributes. The unit systems: units.hpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "whirl/tm/set.hpp"

namespace whirl::tm {

using Mat6 = std::array<std::array<double, 6>, 6>;

// Eq. 4.2-4.3: H -= diag(m, m, m, Ip, It, It) omega^2; DOFs x and phi are skipped unless `axial` (they
// were not identified otherwise, and a negative mass would be added there). The set must be in SI.
void removeMass(TransferMatrixSet& tm, double m, double Ip, double It, bool axial);
// The same with the mass properties of each speed (nV values each, in V order): the blades' inertia about the hub
// depends on their pitch, i.e. on each speed's own trim (identify/tm_ops.hpp).
void removeMass(TransferMatrixSet& tm, const std::vector<double>& m, const std::vector<double>& Ip, const std::vector<double>& It,
                bool axial);

// Eq. 4.5-4.6: kg-m-s <-> t-mm-s. Forces N = t mm/s^2 unchanged, moments N m -> N mm (x1000),
// translations m -> mm (x1000), rotations rad; so H_ij scales by (load factor) / (DOF factor).
void convertUnits(TransferMatrixSet& tm, const std::string& to);  // "t-mm-s" or "SI"

// H' = T H T^T with T = blockdiag(R, R), R the rotation from P to the target axes (rows = new axes in P).
void rotateAxes(TransferMatrixSet& tm, const std::array<std::array<double, 3>, 3>& R, const std::string& what);
// Eq. 4.7-4.8: x and y turned by 180 deg (rotation about z by 180 deg).
void turnXY180(TransferMatrixSet& tm);

// Opposite rotation sense: the opposite-sense propeller is the mirror image of this one (through the x-y
// plane of P), so H' = S H S with S = diag(1, 1, -1, -1, -1, 1) (polar vs axial vectors). This equals
// thesis Eq. A.2 on the lateral block (y, z, theta, psi) but, unlike A.2, flips the signs of the
// thrust/torque couplings H_x,phi and H_phi,x (the torque vector turns with the rotation sense).
void flipRotationSense(TransferMatrixSet& tm);
Mat6 rotationFlipSigns();  // element-wise signs S_i S_j
Mat6 thesisA2Signs();      // thesis Eq. A.2, for comparison

// §4.1.4 masks: 1 zero all rows/columns of DOFs x and phi; 2 keep only F_x,x there; 3 zero only the
// couplings of x/phi with the lateral DOFs (keep F_xx, F_x,phi, M_x,x, M_x,phi).
void applyMask(TransferMatrixSet& tm, int mask);
// "none" | "mask1" | "mask2" | "mask3" (the `mask` attribute / model-file key): 0..3; whirl::Error otherwise.
int maskNumber(const std::string& name);
// Whether mask `mask` (1..3) keeps entry (i, j) of H.
bool maskKeeps(int mask, int i, int j);

// The one V-interpolation rule of TMs and of everything tabulated with them (thesis §3.1.3, §4.1.2): knots at
// the identified speeds V (increasing) and, when V[0] > 0, a zero value at V = 0; linear between knots, linear
// extrapolation of the last segment above V.back() (only when `extrapolate`; whirl::Error naming `what`
// otherwise); below V[0] with `quadratic_below` the V[0] value scaled by (v / V[0])^2 instead of the line to zero.
// The value at v is w0 * value[i0] + w1 * value[i1]; i0 = npos stands for the zero knot.
struct SpeedWeights {
    static constexpr std::size_t kZero = static_cast<std::size_t>(-1);
    std::size_t i0 = kZero, i1 = 0;
    double w0 = 0.0, w1 = 0.0;
};
SpeedWeights speedWeights(const std::vector<double>& V, double v, bool quadratic_below, bool extrapolate, const std::string& what);

// §3.1.3 / §4.1.2: TMs at new speeds: linear in V per frequency, with a zero TM at V = 0; below the first
// identified speed V_min optionally the V_min TM scaled by (V / V_min)^2 instead of the line to zero.
// Speeds above the last one are an error unless `extrapolate`.
TransferMatrixSet interpolateV(const TransferMatrixSet& tm, const std::vector<double>& V, bool quadratic_below,
                               bool extrapolate = false);

}  // namespace whirl::tm

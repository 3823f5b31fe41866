// Propeller models for the flutter equation: the hub transfer matrix H(V, omega).
//
// Frame, units and sign (conventions.hpp, SPEC §3): frame P (x along the axis in flight direction),
// SI units, DOF order [x, y, z, phi, theta, psi], loads [Fx, Fy, Fz, Mx, My, Mz] exerted BY the propeller
// ON the hub node, moments about the hub centre. H_ij = dF_i / dX_j for harmonic hub motion
// X = X^ e^{i omega t}; H enters the flutter equation on the right-hand side:
//     M q'' + D q' + K q = [ q_inf Q + sum_p Phi_p^T H_p Phi_p ] q      (thesis Eq. 2.15).
// A real (time-domain) system has H(V, -omega) = conj(H(V, omega)); callers use omega >= 0.
#pragma once

#include "whirl/conventions.hpp"
#include "whirl/flutter/types.hpp"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace whirl::flutter {

class PropellerModel {
public:
    virtual ~PropellerModel() = default;
    // H(V, omega) in frame P, SI. V: airspeed [m/s] >= 0; omega: circular frequency [rad/s] >= 0.
    virtual Mat6c H(double V, double omega) const = 0;
    // dH/domega. Default: central finite difference (one-sided at omega = 0). Models with an
    // analytic derivative override it (the g-method needs dH/ds = -i dH/domega).
    virtual Mat6c dHdomega(double V, double omega) const;
    // One line for logs/outputs: what the model is and whether mass/gyroscopic terms are in it.
    virtual std::string describe() const = 0;
    // Models that are exactly affine in omega, H(V, omega) = H0(V) + i omega H1(V) (Houbolt-Reed, the
    // gyroscopic matrix and sums of them), return true and fill H0, H1; the solvers then project them
    // onto the modes once per speed instead of once per iteration. Default: false (H0, H1 untouched).
    virtual bool affine(double V, Mat6c& H0, Mat6c& H1) const { return false; }
    // Every model is split per speed into the part that is exactly affine in omega and a general (tabulated)
    // rest: H(V, omega) = H0(V) + i omega H1(V) + Hg(V, omega). The solvers continue the affine part exactly
    // (H0 + s H1) and freeze or expand only Hg, so a sum of an identified TM and a gyroscopic matrix keeps the
    // gyroscopic term's exact frequency dependence. split() fills H0, H1 and returns whether Hg is non-zero;
    // generalH and generalDHdomega evaluate Hg and dHg/domega. Defaults: an affine model has Hg = 0, any other
    // model is all general (H0 = H1 = 0, Hg = H). Sums split part by part.
    virtual bool split(double V, Mat6c& H0, Mat6c& H1) const;
    virtual Mat6c generalH(double V, double omega) const;
    virtual Mat6c generalDHdomega(double V, double omega) const;
    // Whether H(V, omega) lies outside the data the model was built from (a TM evaluated beyond its speed or
    // frequency table by an allowed extrapolation): a root or crossing found there is marked extrapolated.
    virtual bool extrapolated(double V, double omega) const { return false; }
    // The lowest circular frequency [rad/s] of the model's data (a TM table starting above 0 Hz); 0 for models
    // defined down to omega = 0. The static (omega = 0) stiffness of the flutter equation takes a tabulated term
    // there when its table has no 0 entry.
    virtual double lowestOmega() const { return 0.0; }
};

// ---------------------------------------------------------------------------------------------
// Orientation transforms of classical HR matrices (thesis Eq. 4.12-4.15, App. A.1). 4x4 sign
// matrices in the order [y, z, theta, psi], applied element-wise: K' = K o T, D' = D o T.
//   T_Omega: opposite rotation sense; T_XY: frame turned 180 deg about z (x and y reversed);
//   T_FD: opposite flight direction = T_XY o T_Omega.
// ---------------------------------------------------------------------------------------------
Mat4d transformOmega();
Mat4d transformXY();
Mat4d transformFD();
// Element-wise product with a 4x4 sign matrix of the [y,z,theta,psi] block of a 6x6 matrix (the
// x and phi rows/columns are left as they are).
Mat6d applyHrTransform(const Mat6d& A, const Mat4d& T);
// General re-orientation of a 6x6 hub matrix: with R the rotation from frame P to frame P'
// (v' = R v), H' = T H T^T, T = blockdiag(R, R) (SPEC §5).
Mat6c rotateHubMatrix(const Mat6c& H, const Eigen::Matrix3d& R);

// ---------------------------------------------------------------------------------------------
// Houbolt-Reed propeller (thesis Eq. 2.16-2.19): H = K_prop + i omega D_prop (+ gyroscopic term if
// polar_inertia > 0). Rigid blades, strip theory, no steady loading, no induced flow, no drag,
// lift slope a per strip; the derivatives are re-derived in frame P for both rotation senses
// (see houbolt_reed.cpp for the derivation). The finite-blade (tip-loss) correction of classical
// HR is not applied (SPEC §4: disabled for comparison with the strip TMs).
// Lift lag (LiftLag): Theodorsen's lift deficiency C(k) = F + iG applied to the circulatory (whole
// quasi-steady) strip lift at the blade's 1/rev reduced frequency k = Omega b / U, b = c/2,
// U = sqrt(V^2 + Omega^2 r^2):
//   At075R   one C(k) at 0.75 R (chord interpolated linearly between the stations), F and G factored out
//            of the strip integrals: the classical Houbolt-Reed derivatives the thesis uses (Eq. 2.16-2.19,
//            "a local Theodorsen function correction" applied to the strip-theory derivatives; README
//            "Houbolt-Reed"). The default.
//   PerStrip each strip at its own k(r), C(k(r)) inside the integrals.
//   None     quasi-steady; H is then exactly K + s D (rational in s).
// In all three the matrices do not depend on the whirl frequency (HR's 1/rev approximation).
// ---------------------------------------------------------------------------------------------
enum class LiftLag { None, PerStrip, At075R };
const char* toString(LiftLag l);              // "none" | "per_strip" | "at_075R" (the model-file words)
LiftLag liftLagFromString(const std::string& s);  // throws whirl::Error naming the choices

struct HouboltReedParams {
    int n_blades = 0;
    double radius = 0.0;              // tip radius R [m]
    std::vector<double> r;            // radial stations [m], increasing, within (0, R]; integrated by trapezoid
    std::vector<double> chord;        // chord at each station [m]
    double omega_rot = 0.0;           // rotor speed Omega [rad/s] (> 0)
    double rho = kThesisSeaLevelRho_kg_m3;  // air density [kg/m^3] (the loaders set the file's)
    double lift_slope = 2.0 * kPi;    // per rad
    LiftLag lift_lag = LiftLag::At075R;  // Theodorsen C(k) at 1/rev: one at 0.75 R (classical HR), per strip, none
    RotationSense sense = RotationSense::MinusX;
    double polar_inertia = 0.0;       // I_p [kg m^2] of the rotating parts for the gyroscopic term (0 = none)
};

// The 16 HR derivatives with the classical normalisation of Eq. 2.18/2.19 (force derivatives with
// the 2R factor, e.g. K_z,theta = 2 pi q R^3 C_ztheta / (2R)), in frame P for the model's sense.
struct HrDerivatives {
    double Cy_theta, Cy_psi, Cz_theta, Cz_psi, Cm_theta, Cm_psi, Cn_theta, Cn_psi;
    double Cy_q, Cy_r, Cz_q, Cz_r, Cm_q, Cm_r, Cn_q, Cn_r;
    double I1, I2, I3;  // quasi-steady integrals (SPEC §6), for reference
};

// The Houbolt-Reed form shared by both HR models: H(V, omega) = K(V) + i omega (D(V) + Gd), exactly affine in
// omega (rational in s: K + s (D + Gd)). K and D are the aerodynamic stiffness and damping (6x6, frame P, only the
// y, z, theta, psi block non-zero), which each model computes in matrices(); Gd is the gyroscopic matrix of the
// polar inertia of the rotating parts (GyroscopicPropeller::matrix; zero without polar inertia).
class HrPropellerBase : public PropellerModel {
public:
    Mat6c H(double V, double omega) const override;
    Mat6c dHdomega(double V, double omega) const override;
    bool affine(double V, Mat6c& H0, Mat6c& H1) const override;  // H0 = K, H1 = D + Gd
    // Aerodynamic stiffness K and damping D (6x6, only the y,z,theta,psi block is non-zero), frame P.
    Mat6d stiffness(double V) const;
    Mat6d damping(double V) const;
    // Gyroscopic damping-like matrix Gd with H_gyro = i omega Gd (zero if polar_inertia == 0).
    Mat6d gyroscopic() const;

protected:
    HrPropellerBase(double polar_inertia, double omega_rot, RotationSense sense);
    // K(V) and D(V); throws whirl::Error for an invalid airspeed
    virtual void matrices(double V, Mat6d& K, Mat6d& D) const = 0;

private:
    double polar_inertia_, omega_rot_;
    RotationSense sense_;
};

class HouboltReedPropeller final : public HrPropellerBase {
public:
    explicit HouboltReedPropeller(HouboltReedParams p);  // validates; throws whirl::Error
    std::string describe() const override;
    // Derivatives (needs V > 0) as they would be quoted for Eq. 2.18/2.19.
    HrDerivatives derivatives(double V) const;
    const HouboltReedParams& params() const { return p_; }

private:
    void matrices(double V, Mat6d& K, Mat6d& D) const override;
    void integrate(double V, Mat6d& K, Mat6d& D) const;
    HouboltReedParams p_;
    // one-entry cache: the solvers evaluate H at one V for many frequencies
    mutable std::mutex cacheMutex_;
    mutable double cacheV_ = -1.0;
    mutable Mat6d cacheK_, cacheD_;
};

// HR stiffness and damping (6x6, frame P, SI) from a derivative set with the normalisation of thesis
// Eq. 2.18/2.19 (f = 2 pi q R^3, q = rho V^2 / 2):
//   K_[y,z],[theta,psi] = f C_[y,z][theta,psi] / (2R),   K_[theta,psi],[theta,psi] = f C_[m,n][theta,psi],
//   D_[y,z],[theta,psi] = f C_[y,z][q,r] / (2V),         D_[theta,psi],[theta,psi] = f C_[m,n][q,r] R / V,
// and the translational-velocity columns of strip theory (a hub velocity z' acts as an inflow angle
// z'/V like theta, y' like -psi): D_.,z = K_.,theta / V, D_.,y = -K_.,psi / V. V = 0 gives zeros.
void hrMatricesFromDerivatives(const HrDerivatives& d, double V, double rho, double R, Mat6d& K, Mat6d& D);

// Houbolt-Reed propeller from derivatives given by the user (NASA TN D-659 charts, another code): one
// set, or sets tabulated against the advance ratio J = V / (n D) = pi V / (Omega R) and interpolated
// linearly (held constant outside the table). The derivatives are in frame P for `sense`, or in another
// orientation together with the element-wise sign matrix `transform` (T_Omega, T_XY, T_FD) that takes
// them to P. polar_inertia > 0 adds the gyroscopic matrix (as HouboltReedPropeller).
struct HrDerivativeSet {
    double radius = 0.0;     // R of the normalisation [m]
    double omega_rot = 0.0;  // rotor speed [rad/s] (advance ratio, gyroscopic term)
    double rho = kThesisSeaLevelRho_kg_m3;  // [kg/m^3] (the loaders set the file's)
    RotationSense sense = RotationSense::MinusX;
    double polar_inertia = 0.0;
    Mat4d transform = Mat4d::Ones();  // applied element-wise to the [y,z,theta,psi] blocks of K and D
    bool tabulated_in_J = false;
    std::vector<double> J;             // increasing (tabulated_in_J)
    std::vector<HrDerivatives> sets;   // one (constant) or one per J
    std::string label = "Houbolt-Reed derivative set";
};
class DerivativeHrPropeller final : public HrPropellerBase {
public:
    explicit DerivativeHrPropeller(HrDerivativeSet set);  // validates; throws whirl::Error
    std::string describe() const override;
    HrDerivatives derivativesAt(double V) const;  // the (interpolated) set used at V
    const HrDerivativeSet& set() const { return s_; }

private:
    void matrices(double V, Mat6d& K, Mat6d& D) const override;
    HrDerivativeSet s_;
};

// ---------------------------------------------------------------------------------------------
// Added gyroscopic matrix of rotating inertia that is not in the propeller model (I_p,add, SPEC §4):
// the rotor's angular momentum h = s I Omega n (n: the tilted axis, s = rotationSign) gives the hub
// M = -dh/dt, i.e. H_theta,psi = -s i omega I Omega, H_psi,theta = +s i omega I Omega.
// ---------------------------------------------------------------------------------------------
class GyroscopicPropeller final : public PropellerModel {
public:
    GyroscopicPropeller(double polar_inertia, double omega_rot, RotationSense sense);
    Mat6c H(double V, double omega) const override;
    Mat6c dHdomega(double V, double omega) const override;
    std::string describe() const override;
    bool affine(double V, Mat6c& H0, Mat6c& H1) const override;
    // Gd with H = i omega Gd.
    static Mat6d matrix(double polar_inertia, double omega_rot, RotationSense sense);

private:
    double I_, Omega_;
    RotationSense sense_;
};

// ---------------------------------------------------------------------------------------------
// Tabulated transfer matrices in memory (an identified TM set after post-processing): speeds V[iv]
// (m/s, increasing), frequencies f[jf] (Hz, increasing, >= 0), H[iv][jf] (6x6, frame P, SI).
// Evaluated by a cubic spline (not-a-knot ends, exact for cubics) in frequency (per element, per speed) and linear interpolation
// in V, with a zero TM at V = 0 added when the table starts above 0 (thesis §4.1.2), or optionally the
// lowest TM scaled by (V / V_min)^2 (SPEC §4). Outside the tables: whirl::Error unless allowed.
// ---------------------------------------------------------------------------------------------
struct TabulatedTmOptions {
    enum class LowSpeed { ZeroAtV0, QuadraticScaling };
    LowSpeed low_speed = LowSpeed::ZeroAtV0;
    bool allow_v_extrapolation = false;          // linear extrapolation above the last speed
    bool allow_frequency_extrapolation = false;  // hold the end values outside [f_min, f_max]
    std::string label = "tabulated TM";
};

template <class Mat>
class CubicSpline;  // flutter/src/cubic_spline.hpp

class TabulatedPropeller final : public PropellerModel {
public:
    TabulatedPropeller(std::vector<double> V, std::vector<double> f_hz, std::vector<std::vector<Mat6c>> H,
                       TabulatedTmOptions opt = {});
    Mat6c H(double V, double omega) const override;
    std::string describe() const override;
    bool extrapolated(double V, double omega) const override;  // V above the last speed, f outside the table
    double lowestOmega() const override { return 2.0 * kPi * f_.front(); }
    double vMin() const { return V_.front(); }
    double vMax() const { return V_.back(); }

private:
    Mat6c atSpeedIndex(std::size_t iv, double f_hz) const;
    std::vector<double> V_, f_;
    std::vector<std::shared_ptr<const CubicSpline<Mat6c>>> spline_;  // per speed: the cubic spline in frequency
    TabulatedTmOptions opt_;
};

// ---------------------------------------------------------------------------------------------
// Steady-load term of a hub-fixed TM (conventions.hpp, "The frame of the identified hub loads"; the
// derivation is in docs/steady-loads.md): the generalised force of the trim's steady shaft-torque reaction
// M0_x (the propeller's moment on the hub about x_P) on the structure's rotation axes, which the hub-fixed
// loads of a TM leave out. A real matrix, constant in omega, proportional to M0_x; the steady thrust gives no
// term for a hub on a rigid shaft to its pivot (see there).
// ---------------------------------------------------------------------------------------------
enum class HubKinematics { None, GimbalPitchYaw, GimbalYawPitch, RotationVector };
const char* toString(HubKinematics k);  // "none" | "gimbal_pitch_yaw" | "gimbal_yaw_pitch" | "rotation_vector"
HubKinematics parseHubKinematics(const std::string& s);  // the names of toString; whirl::Error otherwise
// The 6x6 hub matrix (loads [Fx..Mz] per hub DOF [x..psi], right-hand side of the flutter equation like H)
// of a steady hub moment M0_x [N m] about x_P:
//   gimbal_pitch_yaw: (theta, psi) = M0_x;  gimbal_yaw_pitch: (psi, theta) = -M0_x;
//   rotation_vector: (theta, psi) = M0_x / 2, (psi, theta) = -M0_x / 2;  none: zero.
Mat6d steadyLoadMatrix(HubKinematics k, double M0x);

// The steady-load term per airspeed: M0_x tabulated at speeds V (m/s, increasing) and interpolated linearly,
// below the first speed towards 0 at V = 0 (linear, or scaled by (V / V_min)^2 as the TM's low-speed option),
// above the last one an error unless extrapolation is allowed (the TM's options, so both parts agree).
class SteadyLoadPropeller final : public PropellerModel {
public:
    SteadyLoadPropeller(HubKinematics k, std::vector<double> V, std::vector<double> M0x, TabulatedTmOptions opt = {});
    Mat6c H(double V, double omega) const override;
    Mat6c dHdomega(double V, double omega) const override;
    std::string describe() const override;
    bool affine(double V, Mat6c& H0, Mat6c& H1) const override;
    bool extrapolated(double V, double omega) const override;  // V above the last speed
    double torqueMoment(double V) const;  // M0_x(V) [N m]

private:
    HubKinematics k_;
    std::vector<double> V_, M_;
    TabulatedTmOptions opt_;
};

// Sum of several models at one hub (e.g. an identified TM plus the added gyroscopic matrix).
class SumPropeller final : public PropellerModel {
public:
    explicit SumPropeller(std::vector<std::shared_ptr<const PropellerModel>> parts);
    Mat6c H(double V, double omega) const override;
    Mat6c dHdomega(double V, double omega) const override;
    std::string describe() const override;
    bool affine(double V, Mat6c& H0, Mat6c& H1) const override;  // true when every part is affine
    bool split(double V, Mat6c& H0, Mat6c& H1) const override;    // the parts' affine terms summed
    Mat6c generalH(double V, double omega) const override;        // the parts' general terms summed
    Mat6c generalDHdomega(double V, double omega) const override;
    bool extrapolated(double V, double omega) const override;     // any part extrapolated
    double lowestOmega() const override;                           // the largest of the parts'

private:
    std::vector<std::shared_ptr<const PropellerModel>> parts_;
};

}  // namespace whirl::flutter

// Generic propeller-model pieces: finite-difference derivative, orientation transforms, added
// gyroscopic matrix, tabulated TMs, sums.
#include "whirl/flutter/propeller.hpp"
#include "whirl/tm/ops.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace whirl::flutter {

Mat6c PropellerModel::dHdomega(double V, double omega) const {
    const double h = 1e-6 * std::max(1.0, std::abs(omega));
    if (omega >= h) return (H(V, omega + h) - H(V, omega - h)) / (2.0 * h);
    return (H(V, omega + h) - H(V, omega)) / h;
}

bool PropellerModel::split(double V, Mat6c& H0, Mat6c& H1) const {
    if (affine(V, H0, H1)) return false;
    H0.setZero();
    H1.setZero();
    return true;
}
Mat6c PropellerModel::generalH(double V, double omega) const {
    Mat6c a0, a1;
    return affine(V, a0, a1) ? Mat6c(Mat6c::Zero()) : H(V, omega);
}
Mat6c PropellerModel::generalDHdomega(double V, double omega) const {
    Mat6c a0, a1;
    return affine(V, a0, a1) ? Mat6c(Mat6c::Zero()) : dHdomega(V, omega);
}

// ---- transforms (thesis Eq. 4.12-4.15) ----
Mat4d transformOmega() {
    Mat4d T;
    T << 1, -1, -1, 1,  //
        -1, 1, 1, -1,   //
        -1, 1, 1, -1,   //
        1, -1, -1, 1;
    return T;
}
Mat4d transformXY() {
    Mat4d T;
    T << 1, -1, 1, -1,  //
        -1, 1, -1, 1,   //
        1, -1, 1, -1,   //
        -1, 1, -1, 1;
    return T;
}
Mat4d transformFD() {
    Mat4d T;
    T << 1, 1, -1, -1,  //
        1, 1, -1, -1,   //
        -1, -1, 1, 1,   //
        -1, -1, 1, 1;
    return T;
}

Mat6d applyHrTransform(const Mat6d& A, const Mat4d& T) {
    Mat6d out = A;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out(kHrDofs[i], kHrDofs[j]) = A(kHrDofs[i], kHrDofs[j]) * T(i, j);
    return out;
}

Mat6c rotateHubMatrix(const Mat6c& H, const Eigen::Matrix3d& R) {
    Mat6d T = Mat6d::Zero();
    T.topLeftCorner<3, 3>() = R;
    T.bottomRightCorner<3, 3>() = R;
    return T.cast<cdouble>() * H * T.transpose().cast<cdouble>();
}

// ---- added gyroscopic matrix ----
GyroscopicPropeller::GyroscopicPropeller(double polar_inertia, double omega_rot, RotationSense sense)
    : I_(polar_inertia), Omega_(omega_rot), sense_(sense) {
    if (!std::isfinite(I_) || I_ < 0.0)
        throw Error(fmt::format("gyroscopic matrix: polar inertia must be finite and >= 0 (got {})", I_));
    if (!std::isfinite(Omega_)) throw Error("gyroscopic matrix: rotor speed must be finite");
}

Mat6d GyroscopicPropeller::matrix(double I, double Omega, RotationSense sense) {
    // h = s I Omega n, n = e_x + r x e_x = (1, psi, -theta); hub moment M = -dh/dt.
    const double s = rotationSign(sense);
    Mat6d G = Mat6d::Zero();
    G(kTheta, kPsi) = -s * I * Omega;
    G(kPsi, kTheta) = +s * I * Omega;
    return G;
}

Mat6c GyroscopicPropeller::H(double, double omega) const {
    return cdouble(0.0, omega) * matrix(I_, Omega_, sense_).cast<cdouble>();
}
Mat6c GyroscopicPropeller::dHdomega(double, double) const {
    return cdouble(0.0, 1.0) * matrix(I_, Omega_, sense_).cast<cdouble>();
}
bool GyroscopicPropeller::affine(double, Mat6c& H0, Mat6c& H1) const {
    H0.setZero();
    H1 = matrix(I_, Omega_, sense_).cast<cdouble>();
    return true;
}
std::string GyroscopicPropeller::describe() const {
    return fmt::format("added gyroscopic matrix I = {} kg m^2, Omega = {} rad/s, rotation {} (gyroscopic only)", I_,
                       Omega_, toString(sense_));
}

// ---- tabulated TMs ----
namespace {
// Cubic spline second derivatives for matrix-valued data y[j] on grid x[j], "not-a-knot" ends (third
// derivative continuous at x[1] and x[n-2]): exact for cubic polynomials, so the mass term -M omega^2 of
// an identified TM is reproduced down to f = 0. Fewer than 4 points: natural spline (linear for 2).
std::vector<Mat6c> splineSecondDerivatives(const std::vector<double>& x, const std::vector<Mat6c>& y) {
    const std::size_t n = x.size();
    std::vector<Mat6c> y2(n, Mat6c::Zero());
    if (n < 3) return y2;
    // rows i = 1..n-2: a_i y2_{i-1} + b_i y2_i + c_i y2_{i+1} = r_i
    std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0);
    std::vector<Mat6c> r(n, Mat6c::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        a[i] = hl;
        b[i] = 2.0 * (hl + hr);
        c[i] = hr;
        r[i] = 6.0 * ((y[i + 1] - y[i]) / hr - (y[i] - y[i - 1]) / hl);
    }
    const bool notAKnot = n >= 4;
    const double h0 = x[1] - x[0], h1 = x[2] - x[1], hm = x[n - 1] - x[n - 2], hm1 = x[n - 2] - x[n - 3];
    if (notAKnot) {
        // y2_0 = (1 + h0/h1) y2_1 - (h0/h1) y2_2 ;  y2_{n-1} = (1 + hm/hm1) y2_{n-2} - (hm/hm1) y2_{n-3}
        b[1] += a[1] * (1.0 + h0 / h1);
        c[1] -= a[1] * h0 / h1;
        a[1] = 0.0;
        b[n - 2] += c[n - 2] * (1.0 + hm / hm1);
        a[n - 2] -= c[n - 2] * hm / hm1;
        c[n - 2] = 0.0;
    }
    // Thomas algorithm on rows 1..n-2
    std::vector<double> cp(n, 0.0);
    std::vector<Mat6c> dp(n, Mat6c::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double den = b[i] - (i > 1 ? a[i] * cp[i - 1] : 0.0);
        cp[i] = c[i] / den;
        dp[i] = (r[i] - (i > 1 ? Mat6c(a[i] * dp[i - 1]) : Mat6c(Mat6c::Zero()))) / den;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        y2[i] = dp[i] - (i + 2 < n ? Mat6c(cp[i] * y2[i + 1]) : Mat6c(Mat6c::Zero()));
        if (i == 1) break;
    }
    if (notAKnot) {
        y2[0] = (1.0 + h0 / h1) * y2[1] - (h0 / h1) * y2[2];
        y2[n - 1] = (1.0 + hm / hm1) * y2[n - 2] - (hm / hm1) * y2[n - 3];
    }
    return y2;
}
}  // namespace

TabulatedPropeller::TabulatedPropeller(std::vector<double> V, std::vector<double> f_hz,
                                       std::vector<std::vector<Mat6c>> H, TabulatedTmOptions opt)
    : V_(std::move(V)), f_(std::move(f_hz)), H_(std::move(H)), opt_(std::move(opt)) {
    const std::string who = opt_.label;
    if (V_.empty()) throw Error(fmt::format("{}: the speed list is empty", who));
    if (f_.empty()) throw Error(fmt::format("{}: the frequency list is empty", who));
    for (std::size_t i = 0; i < V_.size(); ++i) {
        if (!std::isfinite(V_[i]) || V_[i] < 0.0)
            throw Error(fmt::format("{}: speed V[{}] must be finite and >= 0 (got {})", who, i, V_[i]));
        if (i > 0 && !(V_[i] > V_[i - 1]))
            throw Error(fmt::format("{}: speeds must increase strictly (V[{}] = {} after {})", who, i, V_[i], V_[i - 1]));
    }
    for (std::size_t j = 0; j < f_.size(); ++j) {
        if (!std::isfinite(f_[j]) || f_[j] < 0.0)
            throw Error(fmt::format("{}: frequency f[{}] must be finite and >= 0 Hz (got {})", who, j, f_[j]));
        if (j > 0 && !(f_[j] > f_[j - 1]))
            throw Error(fmt::format("{}: frequencies must increase strictly (f[{}] = {} after {})", who, j, f_[j], f_[j - 1]));
    }
    if (H_.size() != V_.size())
        throw Error(fmt::format("{}: H has {} speed entries, the speed list {}", who, H_.size(), V_.size()));
    for (std::size_t i = 0; i < H_.size(); ++i) {
        if (H_[i].size() != f_.size())
            throw Error(fmt::format("{}: H[{}] has {} frequency entries, the frequency list {}", who, i, H_[i].size(),
                                    f_.size()));
        for (std::size_t j = 0; j < f_.size(); ++j)
            if (!H_[i][j].allFinite()) throw Error(fmt::format("{}: H[{}][{}] has a non-finite entry", who, i, j));
    }
    H2_.reserve(H_.size());
    for (const auto& row : H_) H2_.push_back(splineSecondDerivatives(f_, row));
}

Mat6c TabulatedPropeller::atSpeedIndex(std::size_t iv, double f) const {
    const auto& y = H_[iv];
    const auto& y2 = H2_[iv];
    const std::size_t n = f_.size();
    const double tol = 1e-9 * std::max(1.0, f_.back());
    if (f < f_.front() - tol || f > f_.back() + tol) {
        if (!opt_.allow_frequency_extrapolation)
            throw Error(fmt::format("{}: frequency {:.6g} Hz is outside the table [{:.6g}, {:.6g}] Hz (allow frequency "
                                    "extrapolation to hold the end values)",
                                    opt_.label, f, f_.front(), f_.back()));
        return f < f_.front() ? y.front() : y.back();
    }
    if (n == 1) return y[0];
    f = std::clamp(f, f_.front(), f_.back());
    std::size_t j = static_cast<std::size_t>(std::upper_bound(f_.begin(), f_.end(), f) - f_.begin());
    j = std::clamp<std::size_t>(j, 1, n - 1) - 1;
    const double h = f_[j + 1] - f_[j];
    const double A = (f_[j + 1] - f) / h, B = 1.0 - A;
    return A * y[j] + B * y[j + 1] + ((A * A * A - A) * y2[j] + (B * B * B - B) * y2[j + 1]) * (h * h / 6.0);
}

Mat6c TabulatedPropeller::H(double V, double omega) const {
    if (!std::isfinite(V) || V < 0.0) throw Error(fmt::format("{}: airspeed must be >= 0 (got {})", opt_.label, V));
    const bool neg = omega < 0.0;
    const double f = std::abs(omega) / (2.0 * kPi);
    // the one V-interpolation rule of TMs (whirl/tm/ops.hpp), the same as `whirl tm interpolate`
    const tm::SpeedWeights w = tm::speedWeights(V_, V, opt_.low_speed == TabulatedTmOptions::LowSpeed::QuadraticScaling,
                                                opt_.allow_v_extrapolation, opt_.label);
    Mat6c out = w.w1 * atSpeedIndex(w.i1, f);
    if (w.i0 != tm::SpeedWeights::kZero) out += w.w0 * atSpeedIndex(w.i0, f);
    return neg ? Mat6c(out.conjugate()) : out;
}

bool TabulatedPropeller::extrapolated(double V, double omega) const {
    const double f = std::abs(omega) / (2.0 * kPi), tol = 1e-9 * std::max(1.0, f_.back());
    return V > V_.back() * (1.0 + 1e-12) || f < f_.front() - tol || f > f_.back() + tol;
}

std::string TabulatedPropeller::describe() const {
    return fmt::format("{}: {} speeds [{:.6g}, {:.6g}] m/s x {} frequencies [{:.6g}, {:.6g}] Hz, cubic spline in f, "
                       "linear in V",
                       opt_.label, V_.size(), V_.front(), V_.back(), f_.size(), f_.front(), f_.back());
}

// ---- steady-load term of a hub-fixed TM (docs/steady-loads.md) ----
const char* toString(HubKinematics k) {
    switch (k) {
        case HubKinematics::GimbalPitchYaw: return "gimbal_pitch_yaw";
        case HubKinematics::GimbalYawPitch: return "gimbal_yaw_pitch";
        case HubKinematics::RotationVector: return "rotation_vector";
        default: return "none";
    }
}

HubKinematics parseHubKinematics(const std::string& s) {
    for (HubKinematics k : {HubKinematics::None, HubKinematics::GimbalPitchYaw, HubKinematics::GimbalYawPitch, HubKinematics::RotationVector})
        if (s == toString(k)) return k;
    throw Error(fmt::format("steady loads: unknown hub kinematics '{}' (none, gimbal_pitch_yaw, gimbal_yaw_pitch, rotation_vector)", s));
}

Mat6d steadyLoadMatrix(HubKinematics k, double M0x) {
    // Generalised force of a hub-fixed steady moment M0 = M0_x e_x on the rotation axes of the structure,
    // Q_i = M0 . Omega_i(q) with Omega_i the partial angular velocities in the hub's own axes (linear in q):
    //   gimbal pitch-yaw (R = R_y(theta) R_z(psi)): Omega_theta = e_y + psi e_x, Omega_psi = e_z;
    //   gimbal yaw-pitch (R = R_z(psi) R_y(theta)): Omega_theta = e_y, Omega_psi = e_z - theta e_x;
    //   rotation vector phi: Omega = (1 - [phi x] / 2) phi', Q = (1 + [phi x] / 2) M0 (Argyris' semi-tangential
    //   moment, Argyris 1982, "An excursion into large rotations", CMAME 32).
    Mat6d K = Mat6d::Zero();
    switch (k) {
        case HubKinematics::GimbalPitchYaw: K(kTheta, kPsi) = M0x; break;
        case HubKinematics::GimbalYawPitch: K(kPsi, kTheta) = -M0x; break;
        case HubKinematics::RotationVector:
            K(kTheta, kPsi) = 0.5 * M0x;
            K(kPsi, kTheta) = -0.5 * M0x;
            break;
        default: break;
    }
    return K;
}

SteadyLoadPropeller::SteadyLoadPropeller(HubKinematics k, std::vector<double> V, std::vector<double> M0x, TabulatedTmOptions opt)
    : k_(k), V_(std::move(V)), M_(std::move(M0x)), opt_(std::move(opt)) {
    if (V_.empty() || V_.size() != M_.size())
        throw Error(fmt::format("{}: steady loads need one torque per speed ({} speeds, {} values)", opt_.label, V_.size(), M_.size()));
    for (std::size_t i = 0; i < V_.size(); ++i) {
        if (!std::isfinite(V_[i]) || V_[i] < 0.0 || (i > 0 && !(V_[i] > V_[i - 1])))
            throw Error(fmt::format("{}: steady-load speeds must be finite, >= 0 and increasing (V[{}] = {})", opt_.label, i, V_[i]));
        if (!std::isfinite(M_[i]))
            throw Error(fmt::format("{}: the steady torque at V = {:g} m/s is not finite (no trim recorded?)", opt_.label, V_[i]));
    }
}

double SteadyLoadPropeller::torqueMoment(double V) const {
    // the TM's own V interpolation (whirl/tm/ops.hpp): the steady torque goes with the TM it was trimmed for
    const tm::SpeedWeights w = tm::speedWeights(V_, V, opt_.low_speed == TabulatedTmOptions::LowSpeed::QuadraticScaling,
                                                opt_.allow_v_extrapolation, opt_.label);
    return w.w1 * M_[w.i1] + (w.i0 != tm::SpeedWeights::kZero ? w.w0 * M_[w.i0] : 0.0);
}

Mat6c SteadyLoadPropeller::H(double V, double) const { return steadyLoadMatrix(k_, torqueMoment(V)).cast<cdouble>(); }
Mat6c SteadyLoadPropeller::dHdomega(double, double) const { return Mat6c::Zero(); }
bool SteadyLoadPropeller::affine(double V, Mat6c& H0, Mat6c& H1) const {
    H0 = H(V, 0.0);
    H1.setZero();
    return true;
}
bool SteadyLoadPropeller::extrapolated(double V, double) const { return V > V_.back() * (1.0 + 1e-12); }
std::string SteadyLoadPropeller::describe() const {
    return fmt::format("steady-load term of the hub-fixed TM ({}; steady torque reaction M0_x {:.6g} .. {:.6g} N m over {:.6g} .. "
                       "{:.6g} m/s)",
                       toString(k_), *std::min_element(M_.begin(), M_.end()), *std::max_element(M_.begin(), M_.end()), V_.front(),
                       V_.back());
}

// ---- sums ----
SumPropeller::SumPropeller(std::vector<std::shared_ptr<const PropellerModel>> parts) : parts_(std::move(parts)) {
    if (parts_.empty()) throw Error("propeller sum: no models given");
    for (std::size_t i = 0; i < parts_.size(); ++i)
        if (!parts_[i]) throw Error(fmt::format("propeller sum: model {} is null", i));
}
Mat6c SumPropeller::H(double V, double omega) const {
    Mat6c out = Mat6c::Zero();
    for (const auto& p : parts_) out += p->H(V, omega);
    return out;
}
Mat6c SumPropeller::dHdomega(double V, double omega) const {
    Mat6c out = Mat6c::Zero();
    for (const auto& p : parts_) out += p->dHdomega(V, omega);
    return out;
}
bool SumPropeller::affine(double V, Mat6c& H0, Mat6c& H1) const {
    Mat6c a0 = Mat6c::Zero(), a1 = Mat6c::Zero(), p0, p1;
    for (const auto& p : parts_) {
        if (!p->affine(V, p0, p1)) return false;
        a0 += p0;
        a1 += p1;
    }
    H0 = a0;
    H1 = a1;
    return true;
}
bool SumPropeller::split(double V, Mat6c& H0, Mat6c& H1) const {
    Mat6c a0 = Mat6c::Zero(), a1 = Mat6c::Zero(), p0, p1;
    bool general = false;
    for (const auto& p : parts_) {
        general = p->split(V, p0, p1) || general;
        a0 += p0;
        a1 += p1;
    }
    H0 = a0;
    H1 = a1;
    return general;
}
Mat6c SumPropeller::generalH(double V, double omega) const {
    Mat6c out = Mat6c::Zero();
    for (const auto& p : parts_) out += p->generalH(V, omega);
    return out;
}
Mat6c SumPropeller::generalDHdomega(double V, double omega) const {
    Mat6c out = Mat6c::Zero();
    for (const auto& p : parts_) out += p->generalDHdomega(V, omega);
    return out;
}
bool SumPropeller::extrapolated(double V, double omega) const {
    for (const auto& p : parts_)
        if (p->extrapolated(V, omega)) return true;
    return false;
}
double SumPropeller::lowestOmega() const {
    double w = 0.0;
    for (const auto& p : parts_) w = std::max(w, p->lowestOmega());
    return w;
}
std::string SumPropeller::describe() const {
    std::string s = "sum of: ";
    for (std::size_t i = 0; i < parts_.size(); ++i) s += (i ? "; " : "") + parts_[i]->describe();
    return s;
}

}  // namespace whirl::flutter

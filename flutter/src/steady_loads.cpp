// The steady-load term of a hub-fixed TM (propeller.hpp; the derivation is in docs/steady-loads.md).
#include "whirl/flutter/propeller.hpp"
#include "whirl/tm/ops.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace whirl::flutter {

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

}  // namespace whirl::flutter

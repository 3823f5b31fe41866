// Houbolt-Reed propeller matrices re-derived in frame P (thesis Eq. 2.16-2.19, App. A.1; SPEC §6).
//
// Derivation (rigid blades, strip theory, no steady lift, no drag, no induced flow):
//   s = rotationSign (rotation vector s Omega e_x); blade azimuth zeta = s Omega t measured from y
//   towards z; e_r = (0, cos zeta, sin zeta); direction of blade motion t = s (0, -sin zeta, cos zeta).
//   Hub motion u = (x, y, z), small rotation r = (phi, theta, psi); tilted axis n' = e_x + r x e_x.
//   Relative air at a strip, in the tilted blade frame:
//     in-plane (against the motion)  U_T = Omega r + s V (theta cos zeta + psi sin zeta)
//                                             + s (-y' sin zeta + z' cos zeta)
//     through the disc (aft)          U_P = V + x' + r (theta' sin zeta - psi' cos zeta)
//   With each strip at its inflow angle (alpha_0 = 0) the lift perturbation per unit span is
//     dL = 1/2 rho c a (V dU_T - Omega r dU_P) = 1/2 rho c a [C_c cos zeta + C_s sin zeta],
//     C_c = s V^2 theta + s V z' + Omega r^2 psi',   C_s = s V^2 psi - s V y' - Omega r^2 theta'
//   along l = (Omega r e_x - V t) / U. Summing N >= 3 blades (sum cos^2 = sum sin^2 = N/2) gives the
//   time-invariant hub loads
//     F_y = N/2 Int A (s V / U) C_s,     F_z = -N/2 Int A (s V / U) C_c,
//     M_y = N/2 Int A (Omega r^2 / U) C_s, M_z = -N/2 Int A (Omega r^2 / U) C_c,   A = rho c a / 2.
//   For s = +1 this is, term by term, the "classical HR definition" of thesis App. A.1 (which thus has
//   the rotation vector along +x); for s = -1 it is the thesis' "opposite rotation" case, and the
//   matrices differ by T_Omega (Eq. 4.12), which the tests check.
//   Lift deficiency: in the rotating blade the perturbation is Re[(C_c - i C_s) e^{i zeta}], a harmonic
//   of frequency s Omega; the circulatory lift is Re[C(s k) (C_c - i C_s) e^{i zeta}] with
//   C(-k) = conj C(k) = F - iG, i.e. C_c -> F C_c + s G C_s, C_s -> F C_s - s G C_c (k = Omega c / (2U)).
//   The whole strip lift is circulatory here (quasi-steady angle of attack, no apparent mass), so C(k)
//   multiplies all of it. lift_lag chooses where k is taken: at 0.75 R for all strips (F, G constant:
//   the classical derivatives, F and G outside the integrals) or at each strip's own radius.
//   The quasi-steady integrals of SPEC §6 follow with eta = r/R, mu = V/(Omega R), w = sqrt(mu^2+eta^2):
//     C_ztheta = -(N a / 2 pi) I1, C_ntheta = -s (N a / 4 pi) I2, C_zr = -s (N a / 2 pi) I2,
//     C_mq = C_nr = -(N a / 4 pi) I3  (SPEC's signs are those of s = +1).
#include "whirl/flutter/propeller.hpp"

#include "whirl/error.hpp"
#include "whirl/flutter/aero.hpp"

#include <fmt/format.h>

#include <cmath>

namespace whirl::flutter {

const char* toString(LiftLag l) {
    switch (l) {
    case LiftLag::None: return "none";
    case LiftLag::PerStrip: return "per_strip";
    case LiftLag::At075R: return "at_075R";
    }
    return "?";
}

LiftLag liftLagFromString(const std::string& s) {
    for (LiftLag l : {LiftLag::None, LiftLag::PerStrip, LiftLag::At075R})
        if (s == toString(l)) return l;
    throw Error(fmt::format("lift lag '{}': must be one of none, per_strip, at_075R", s));
}

namespace {
// Chord at radius x, linear between the stations (x inside [r.front, r.back]).
double chordAt(const std::vector<double>& r, const std::vector<double>& c, double x) {
    std::size_t i = 1;
    while (i + 1 < r.size() && r[i] < x) ++i;
    const double t = (x - r[i - 1]) / (r[i] - r[i - 1]);
    return (1.0 - t) * c[i - 1] + t * c[i];
}
}  // namespace

// ---- the Houbolt-Reed form H = K + i omega (D + Gd) ----
HrPropellerBase::HrPropellerBase(double polar_inertia, double omega_rot, RotationSense sense)
    : polar_inertia_(polar_inertia), omega_rot_(omega_rot), sense_(sense) {}

Mat6d HrPropellerBase::stiffness(double V) const {
    Mat6d K, D;
    matrices(V, K, D);
    return K;
}
Mat6d HrPropellerBase::damping(double V) const {
    Mat6d K, D;
    matrices(V, K, D);
    return D;
}
Mat6d HrPropellerBase::gyroscopic() const { return GyroscopicPropeller::matrix(polar_inertia_, omega_rot_, sense_); }

Mat6c HrPropellerBase::H(double V, double omega) const {
    Mat6d K, D;
    matrices(V, K, D);
    return K.cast<cdouble>() + cdouble(0.0, omega) * (D + gyroscopic()).cast<cdouble>();
}
Mat6c HrPropellerBase::dHdomega(double V, double) const {
    return cdouble(0.0, 1.0) * (damping(V) + gyroscopic()).cast<cdouble>();
}

bool HrPropellerBase::affine(double V, Mat6c& H0, Mat6c& H1) const {
    Mat6d K, D;
    matrices(V, K, D);
    H0 = K.cast<cdouble>();
    H1 = (D + gyroscopic()).cast<cdouble>();
    return true;
}

// ---- Houbolt-Reed from the blade geometry (strip theory) ----
HouboltReedPropeller::HouboltReedPropeller(HouboltReedParams p)
    : HrPropellerBase(p.polar_inertia, p.omega_rot, p.sense), p_(std::move(p)) {
    cacheK_.setZero();
    cacheD_.setZero();
    const std::string who = "Houbolt-Reed propeller";
    if (p_.n_blades < 3)
        throw Error(fmt::format("{}: n_blades must be >= 3 for time-invariant hub loads (got {})", who, p_.n_blades));
    if (!(p_.radius > 0.0) || !std::isfinite(p_.radius))
        throw Error(fmt::format("{}: radius must be > 0 (got {})", who, p_.radius));
    if (!(p_.omega_rot > 0.0) || !std::isfinite(p_.omega_rot))
        throw Error(fmt::format("{}: rotor speed Omega must be > 0 (got {})", who, p_.omega_rot));
    if (!(p_.rho > 0.0) || !std::isfinite(p_.rho)) throw Error(fmt::format("{}: rho must be > 0 (got {})", who, p_.rho));
    if (!(p_.lift_slope > 0.0) || !std::isfinite(p_.lift_slope))
        throw Error(fmt::format("{}: lift slope must be > 0 (got {})", who, p_.lift_slope));
    if (!(p_.polar_inertia >= 0.0) || !std::isfinite(p_.polar_inertia))
        throw Error(fmt::format("{}: polar inertia must be >= 0 (got {})", who, p_.polar_inertia));
    if (p_.r.size() < 2) throw Error(fmt::format("{}: need at least 2 radial stations (got {})", who, p_.r.size()));
    if (p_.chord.size() != p_.r.size())
        throw Error(fmt::format("{}: {} chords for {} radial stations", who, p_.chord.size(), p_.r.size()));
    for (std::size_t i = 0; i < p_.r.size(); ++i) {
        if (!std::isfinite(p_.r[i]) || p_.r[i] < 0.0 || p_.r[i] > p_.radius * (1.0 + 1e-12))
            throw Error(fmt::format("{}: station r[{}] = {} is outside [0, R = {}]", who, i, p_.r[i], p_.radius));
        if (i > 0 && !(p_.r[i] > p_.r[i - 1]))
            throw Error(fmt::format("{}: stations must increase strictly (r[{}] = {} after {})", who, i, p_.r[i],
                                    p_.r[i - 1]));
        if (!std::isfinite(p_.chord[i]) || p_.chord[i] < 0.0)
            throw Error(fmt::format("{}: chord[{}] must be >= 0 (got {})", who, i, p_.chord[i]));
    }
    if (p_.lift_lag == LiftLag::At075R && !(0.75 * p_.radius >= p_.r.front() && 0.75 * p_.radius <= p_.r.back()))
        throw Error(fmt::format("{}: lift lag at_075R needs 0.75 R = {} m inside the stations [{}, {}] m", who, 0.75 * p_.radius,
                                p_.r.front(), p_.r.back()));
}

void HouboltReedPropeller::matrices(double V, Mat6d& K, Mat6d& D) const {
    if (!std::isfinite(V) || V < 0.0) throw Error(fmt::format("Houbolt-Reed propeller: airspeed must be >= 0 (got {})", V));
    std::lock_guard<std::mutex> lock(cacheMutex_);
    if (V != cacheV_) {
        integrate(V, cacheK_, cacheD_);
        cacheV_ = V;
    }
    K = cacheK_;
    D = cacheD_;
}

void HouboltReedPropeller::integrate(double V, Mat6d& K, Mat6d& D) const {
    const double s = rotationSign(p_.sense);
    const double Om = p_.omega_rot;
    // rows: Fy, Fz, My, Mz; columns: y, z, theta, psi, y', z', theta', psi'
    Eigen::Matrix<double, 4, 8> acc = Eigen::Matrix<double, 4, 8>::Zero();
    Eigen::Matrix<double, 4, 8> prev = Eigen::Matrix<double, 4, 8>::Zero();
    const std::size_t n = p_.r.size();
    cdouble C075(1.0, 0.0);  // one C(k) for all strips: k at 0.75 R
    if (p_.lift_lag == LiftLag::At075R) {
        const double r75 = 0.75 * p_.radius, c75 = chordAt(p_.r, p_.chord, r75);
        C075 = theodorsenC(Om * c75 / (2.0 * std::sqrt(V * V + Om * Om * r75 * r75)));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double r = p_.r[i], c = p_.chord[i];
        const double U = std::sqrt(V * V + Om * Om * r * r);
        Eigen::Matrix<double, 4, 8> cur = Eigen::Matrix<double, 4, 8>::Zero();
        if (U > 0.0 && c > 0.0) {
            Eigen::Matrix<double, 1, 8> Cc = Eigen::Matrix<double, 1, 8>::Zero(), Cs = Cc;
            Cc(2) = s * V * V;
            Cc(5) = s * V;
            Cc(7) = Om * r * r;
            Cs(3) = s * V * V;
            Cs(4) = -s * V;
            Cs(6) = -Om * r * r;
            if (p_.lift_lag != LiftLag::None) {
                const cdouble C = p_.lift_lag == LiftLag::PerStrip ? theodorsenC(Om * c / (2.0 * U)) : C075;
                const double F = C.real(), G = C.imag();
                const Eigen::Matrix<double, 1, 8> cc = F * Cc + s * G * Cs, cs = F * Cs - s * G * Cc;
                Cc = cc;
                Cs = cs;
            }
            const double A = 0.5 * p_.n_blades * 0.5 * p_.rho * c * p_.lift_slope;  // N/2 * rho c a / 2
            cur.row(0) = A * (s * V / U) * Cs;
            cur.row(1) = -A * (s * V / U) * Cc;
            cur.row(2) = A * (Om * r * r / U) * Cs;
            cur.row(3) = -A * (Om * r * r / U) * Cc;
        }
        if (i > 0) acc += 0.5 * (p_.r[i] - p_.r[i - 1]) * (prev + cur);
        prev = cur;
    }
    K.setZero();
    D.setZero();
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            K(kHrDofs[a], kHrDofs[b]) = acc(a, b);
            D(kHrDofs[a], kHrDofs[b]) = acc(a, 4 + b);
        }
}

HrDerivatives HouboltReedPropeller::derivatives(double V) const {
    if (!(V > 0.0)) throw Error(fmt::format("Houbolt-Reed derivatives need V > 0 (got {})", V));
    Mat6d K, D;
    matrices(V, K, D);
    const double R = p_.radius, q = 0.5 * p_.rho * V * V, f = 2.0 * kPi * q * R * R * R;
    HrDerivatives d{};
    // Eq. 2.18: K = f [C_y./2R ; C_z./2R ; C_m. ; C_n.] over columns theta, psi
    d.Cy_theta = K(kY, kTheta) * 2.0 * R / f;
    d.Cy_psi = K(kY, kPsi) * 2.0 * R / f;
    d.Cz_theta = K(kZ, kTheta) * 2.0 * R / f;
    d.Cz_psi = K(kZ, kPsi) * 2.0 * R / f;
    d.Cm_theta = K(kTheta, kTheta) / f;
    d.Cm_psi = K(kTheta, kPsi) / f;
    d.Cn_theta = K(kPsi, kTheta) / f;
    d.Cn_psi = K(kPsi, kPsi) / f;
    // Eq. 2.19: columns theta', psi' -> C_.q, C_.r with 2V (forces) and R/V (moments)
    d.Cy_q = D(kY, kTheta) * 2.0 * V / f;
    d.Cy_r = D(kY, kPsi) * 2.0 * V / f;
    d.Cz_q = D(kZ, kTheta) * 2.0 * V / f;
    d.Cz_r = D(kZ, kPsi) * 2.0 * V / f;
    d.Cm_q = D(kTheta, kTheta) * V / (R * f);
    d.Cm_r = D(kTheta, kPsi) * V / (R * f);
    d.Cn_q = D(kPsi, kTheta) * V / (R * f);
    d.Cn_r = D(kPsi, kPsi) * V / (R * f);
    // quasi-steady integrals over the same stations (trapezoid in eta)
    const double mu = V / (p_.omega_rot * R);
    double I1 = 0, I2 = 0, I3 = 0;
    for (std::size_t i = 1; i < p_.r.size(); ++i) {
        auto term = [&](std::size_t j, int which) {
            const double eta = p_.r[j] / R, w = std::sqrt(mu * mu + eta * eta), cr = p_.chord[j] / R;
            if (which == 1) return cr * mu / w;
            if (which == 2) return cr * eta * eta / w;
            return cr * eta * eta * eta * eta / (mu * w);
        };
        const double de = (p_.r[i] - p_.r[i - 1]) / R;
        I1 += 0.5 * de * (term(i - 1, 1) + term(i, 1));
        I2 += 0.5 * de * (term(i - 1, 2) + term(i, 2));
        I3 += 0.5 * de * (term(i - 1, 3) + term(i, 3));
    }
    d.I1 = I1;
    d.I2 = I2;
    d.I3 = I3;
    return d;
}

std::string HouboltReedPropeller::describe() const {
    return fmt::format("Houbolt-Reed: N = {}, R = {} m, Omega = {} rad/s, rho = {}, a = {}, rotation {}, {}{}",
                       p_.n_blades, p_.radius, p_.omega_rot, p_.rho, p_.lift_slope, toString(p_.sense),
                       p_.lift_lag == LiftLag::At075R     ? "Theodorsen lift deficiency at 1/rev, one C(k) at 0.75 R"
                       : p_.lift_lag == LiftLag::PerStrip ? "Theodorsen lift deficiency at 1/rev, per strip"
                                                          : "quasi-steady (no lift lag)",
                       p_.polar_inertia > 0 ? fmt::format(", gyroscopic I_p = {} kg m^2", p_.polar_inertia)
                                            : std::string(", no gyroscopic term"));
}

}  // namespace whirl::flutter

// ---- HR from a derivative set ----
namespace whirl::flutter {

void hrMatricesFromDerivatives(const HrDerivatives& d, double V, double rho, double R, Mat6d& K, Mat6d& D) {
    K.setZero();
    D.setZero();
    if (!(V > 0.0)) return;
    const double q = 0.5 * rho * V * V, f = 2.0 * kPi * q * R * R * R;
    K(kY, kTheta) = f * d.Cy_theta / (2.0 * R);
    K(kY, kPsi) = f * d.Cy_psi / (2.0 * R);
    K(kZ, kTheta) = f * d.Cz_theta / (2.0 * R);
    K(kZ, kPsi) = f * d.Cz_psi / (2.0 * R);
    K(kTheta, kTheta) = f * d.Cm_theta;
    K(kTheta, kPsi) = f * d.Cm_psi;
    K(kPsi, kTheta) = f * d.Cn_theta;
    K(kPsi, kPsi) = f * d.Cn_psi;
    D(kY, kTheta) = f * d.Cy_q / (2.0 * V);
    D(kY, kPsi) = f * d.Cy_r / (2.0 * V);
    D(kZ, kTheta) = f * d.Cz_q / (2.0 * V);
    D(kZ, kPsi) = f * d.Cz_r / (2.0 * V);
    D(kTheta, kTheta) = f * d.Cm_q * R / V;
    D(kTheta, kPsi) = f * d.Cm_r * R / V;
    D(kPsi, kTheta) = f * d.Cn_q * R / V;
    D(kPsi, kPsi) = f * d.Cn_r * R / V;
    for (int row : {kY, kZ, kTheta, kPsi}) {
        D(row, kZ) = K(row, kTheta) / V;
        D(row, kY) = -K(row, kPsi) / V;
    }
}

DerivativeHrPropeller::DerivativeHrPropeller(HrDerivativeSet set)
    : HrPropellerBase(set.polar_inertia, set.omega_rot, set.sense), s_(std::move(set)) {
    const std::string& who = s_.label;
    if (!(s_.radius > 0.0) || !std::isfinite(s_.radius)) throw Error(fmt::format("{}: radius must be > 0 (got {})", who, s_.radius));
    if (!(s_.omega_rot > 0.0) || !std::isfinite(s_.omega_rot))
        throw Error(fmt::format("{}: rotor speed must be > 0 (got {})", who, s_.omega_rot));
    if (!(s_.rho > 0.0)) throw Error(fmt::format("{}: rho must be > 0 (got {})", who, s_.rho));
    if (!(s_.polar_inertia >= 0.0)) throw Error(fmt::format("{}: polar inertia must be >= 0 (got {})", who, s_.polar_inertia));
    if (s_.sets.empty()) throw Error(fmt::format("{}: no derivatives given", who));
    if (s_.tabulated_in_J) {
        if (s_.J.size() != s_.sets.size())
            throw Error(fmt::format("{}: {} advance ratios for {} derivative sets", who, s_.J.size(), s_.sets.size()));
        for (std::size_t i = 1; i < s_.J.size(); ++i)
            if (!(s_.J[i] > s_.J[i - 1]))
                throw Error(fmt::format("{}: advance ratios must increase strictly (J[{}] = {} after {})", who, i, s_.J[i], s_.J[i - 1]));
    } else if (s_.sets.size() != 1) {
        throw Error(fmt::format("{}: {} derivative sets without a parameter to tabulate them against", who, s_.sets.size()));
    }
}

HrDerivatives DerivativeHrPropeller::derivativesAt(double V) const {
    if (!s_.tabulated_in_J || s_.sets.size() == 1) return s_.sets.front();
    const double J = kPi * V / (s_.omega_rot * s_.radius);
    if (J <= s_.J.front()) return s_.sets.front();
    if (J >= s_.J.back()) return s_.sets.back();
    std::size_t i = 1;
    while (s_.J[i] < J) ++i;
    const double t = (J - s_.J[i - 1]) / (s_.J[i] - s_.J[i - 1]);
    const HrDerivatives &a = s_.sets[i - 1], &b = s_.sets[i];
    HrDerivatives d{};
    auto mix = [&](double HrDerivatives::*m) { d.*m = (1.0 - t) * (a.*m) + t * (b.*m); };
    for (auto m : {&HrDerivatives::Cy_theta, &HrDerivatives::Cy_psi, &HrDerivatives::Cz_theta, &HrDerivatives::Cz_psi,
                   &HrDerivatives::Cm_theta, &HrDerivatives::Cm_psi, &HrDerivatives::Cn_theta, &HrDerivatives::Cn_psi,
                   &HrDerivatives::Cy_q, &HrDerivatives::Cy_r, &HrDerivatives::Cz_q, &HrDerivatives::Cz_r,
                   &HrDerivatives::Cm_q, &HrDerivatives::Cm_r, &HrDerivatives::Cn_q, &HrDerivatives::Cn_r,
                   &HrDerivatives::I1, &HrDerivatives::I2, &HrDerivatives::I3})
        mix(m);
    return d;
}

void DerivativeHrPropeller::matrices(double V, Mat6d& K, Mat6d& D) const {
    if (!std::isfinite(V) || V < 0.0) throw Error(fmt::format("{}: airspeed must be >= 0 (got {})", s_.label, V));
    hrMatricesFromDerivatives(derivativesAt(V), V, s_.rho, s_.radius, K, D);
    K = applyHrTransform(K, s_.transform);
    D = applyHrTransform(D, s_.transform);
}
std::string DerivativeHrPropeller::describe() const {
    return fmt::format("{}: R = {} m, Omega = {} rad/s, rho = {}, rotation {}, {}{}", s_.label, s_.radius, s_.omega_rot,
                       s_.rho, toString(s_.sense),
                       s_.tabulated_in_J ? fmt::format("{} sets tabulated in J", s_.sets.size()) : std::string("one set"),
                       s_.polar_inertia > 0 ? fmt::format(", gyroscopic I_p = {} kg m^2", s_.polar_inertia)
                                            : std::string(", no gyroscopic term"));
}

}  // namespace whirl::flutter

#include "whirl/sim/aero.hpp"

#include <algorithm>
#include <cmath>

namespace whirl::sim {

namespace {
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

StripForce calcStripForce(const AeroDefinition& aero, double rho, double chord, double width, const Vec3& w,
                          const Vec3& s1, const Vec3& s2, const Vec3& s3, const double* alpha_lift) {
    (void)s1;
    StripForce out;
    const double w2 = dot(w, s2), w3 = dot(w, s3);
    const double V2 = w2 * w2 + w3 * w3;
    if (V2 <= 0) return out;
    const double V = std::sqrt(V2);
    // relative wind coming from ahead of the leading edge: w ~ -V (cos a s2 + sin a s3)
    out.alpha = std::atan2(-w3, -w2);
    const double cl_lin = aero.cl_alpha * (alpha_lift ? *alpha_lift : out.alpha);
    out.cl = std::clamp(cl_lin, -aero.cl_max, aero.cl_max);
    out.at_cl_max = std::abs(cl_lin) >= aero.cl_max;
    out.cd = aero.cd_min;
    out.q = 0.5 * rho * V2;
    const double area = chord * width;
    // unit vectors in the section plane: drag along the relative wind, lift = s1 x w_hat
    const double u2 = w2 / V, u3 = w3 / V;  // w_hat = u2 s2 + u3 s3; s1 x w_hat = u2 s3 - u3 s2
    const double L = out.q * area * out.cl, D = out.q * area * out.cd;
    for (int i = 0; i < 3; ++i) {
        const double what = u2 * s2[i] + u3 * s3[i];
        const double lift_dir = u2 * s3[i] - u3 * s2[i];
        out.force[i] = L * lift_dir + D * what;
    }
    return out;
}

double annulusMomentumThrust(double rho, double V, double vi, double r, double dr) {
    const double area = 2 * kPi * r * dr;
    if (vi >= kTurbulentWakeInduction * V) return 2 * rho * area * (V + vi) * vi;
    // Buhl's C_T(a_t) times (1/2) rho V^2 A, written in vi = -a_t V (also valid for V = 0)
    return -0.5 * rho * area * (8.0 / 9.0 * V * V + 4.0 / 9.0 * V * vi + 14.0 / 9.0 * vi * vi);
}

}  // namespace whirl::sim

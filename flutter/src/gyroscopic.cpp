// The added gyroscopic matrix of rotating inertia that is not in the propeller model (propeller.hpp).
#include "whirl/flutter/propeller.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace whirl::flutter {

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

}  // namespace whirl::flutter

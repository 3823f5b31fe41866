// The defaults of the propeller-model interface: the finite-difference dH/domega and the split into an affine
// and a general part (propeller.hpp).
#include "whirl/flutter/propeller.hpp"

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

}  // namespace whirl::flutter

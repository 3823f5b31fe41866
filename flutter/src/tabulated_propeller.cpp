// Tabulated transfer matrices (an identified TM set): a cubic spline in frequency, the TMs' V interpolation.
#include "whirl/flutter/propeller.hpp"
#include "whirl/tm/ops.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cubic_spline.hpp"

namespace whirl::flutter {

TabulatedPropeller::TabulatedPropeller(std::vector<double> V, std::vector<double> f_hz,
                                       std::vector<std::vector<Mat6c>> H, TabulatedTmOptions opt)
    : V_(std::move(V)), f_(std::move(f_hz)), opt_(std::move(opt)) {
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
    if (H.size() != V_.size())
        throw Error(fmt::format("{}: H has {} speed entries, the speed list {}", who, H.size(), V_.size()));
    for (std::size_t i = 0; i < H.size(); ++i) {
        if (H[i].size() != f_.size())
            throw Error(fmt::format("{}: H[{}] has {} frequency entries, the frequency list {}", who, i, H[i].size(),
                                    f_.size()));
        for (std::size_t j = 0; j < f_.size(); ++j)
            if (!H[i][j].allFinite()) throw Error(fmt::format("{}: H[{}][{}] has a non-finite entry", who, i, j));
    }
    // per speed: a cubic spline in frequency, not-a-knot ends (exact for cubics, so the mass term -M omega^2 of an
    // identified TM is reproduced down to f = 0)
    spline_.reserve(H.size());
    for (auto& row : H) spline_.push_back(std::make_shared<const CubicSpline<Mat6c>>(f_, std::move(row), SplineEnds::NotAKnot));
}

Mat6c TabulatedPropeller::atSpeedIndex(std::size_t iv, double f) const {
    const CubicSpline<Mat6c>& y = *spline_[iv];
    const double tol = 1e-9 * std::max(1.0, f_.back());
    if (f < f_.front() - tol || f > f_.back() + tol) {
        if (!opt_.allow_frequency_extrapolation)
            throw Error(fmt::format("{}: frequency {:.6g} Hz is outside the table [{:.6g}, {:.6g}] Hz (allow frequency "
                                    "extrapolation to hold the end values)",
                                    opt_.label, f, f_.front(), f_.back()));
        return f < f_.front() ? y.values().front() : y.values().back();
    }
    return y.value(f);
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

}  // namespace whirl::flutter

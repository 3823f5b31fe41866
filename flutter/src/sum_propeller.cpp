// Sums of propeller models at one hub, split part by part (propeller.hpp).
#include "whirl/flutter/propeller.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace whirl::flutter {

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

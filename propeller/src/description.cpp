// The reference description between its stations: linear interpolation of chord, twist, pitch axis and the
// section matrices, scaled by k_scale / m_scale.
#include "whirl/propeller/description.hpp"

#include <algorithm>

#include "whirl/propeller/eigen.hpp"

namespace whirl::propeller {

namespace {
// Interval index and weight for linear interpolation at r (clamped to the blade).
void locate(const std::vector<Station>& st, double r, std::size_t& i, double& w) {
    if (r <= st.front().r) { i = 0; w = 0; return; }
    if (r >= st.back().r) { i = st.size() - 2; w = 1; return; }
    i = static_cast<std::size_t>(std::upper_bound(st.begin(), st.end(), r, [](double x, const Station& s) { return x < s.r; }) - st.begin()) - 1;
    w = (r - st[i].r) / (st[i + 1].r - st[i].r);
}

template <class F>
double interp(const std::vector<Station>& st, double r, F f) {
    std::size_t i;
    double w;
    locate(st, r, i, w);
    return (1 - w) * f(st[i]) + w * f(st[i + 1]);
}

Mat6 interpMatrix(const std::vector<Station>& st, double r, bool stiffness) {
    std::size_t i;
    double w;
    locate(st, r, i, w);
    const Mat6& a = stiffness ? st[i].stiffness : st[i].mass6;
    const Mat6& b = stiffness ? st[i + 1].stiffness : st[i + 1].mass6;
    Mat6 out{};
    for (int p = 0; p < 6; ++p)
        for (int q = 0; q < 6; ++q) out[p][q] = (1 - w) * a[p][q] + w * b[p][q];
    return out;
}

SectionMass sectionMassFromMatrix(const Matrix6d& M) {
    SectionMass s;
    s.m = M(0, 0);
    // lower-left block = m [c]x: (4,0) = m c3, (5,0) = -m c2
    s.cg = {0.0, s.m > 0 ? -M(5, 0) / s.m : 0.0, s.m > 0 ? M(4, 0) / s.m : 0.0};
    const Eigen::Matrix3d J = M.block<3, 3>(3, 3);
    const Eigen::Matrix3d Sig = 0.5 * J.trace() * Eigen::Matrix3d::Identity() - J;
    s.sigma = fromEigen3(Sig);
    return s;
}

}  // namespace

double BladeDefinition::chordAt(double r) const { return interp(stations, r, [](const Station& s) { return s.chord; }); }
double BladeDefinition::twistAt(double r) const { return interp(stations, r, [](const Station& s) { return s.twist; }); }
double BladeDefinition::pitchAxisAt(double r) const { return interp(stations, r, [](const Station& s) { return s.pitch_axis; }); }

Mat6 BladeDefinition::stiffnessAt(double r) const {
    Mat6 C = interpMatrix(stations, r, true);
    for (auto& row : C)
        for (auto& v : row) v *= k_scale;
    return C;
}

SectionMass BladeDefinition::massAt(double r) const {
    SectionMass s = sectionMassFromMatrix(toEigen(interpMatrix(stations, r, false)));
    s.m *= m_scale;
    for (auto& row : s.sigma)
        for (auto& v : row) v *= m_scale;
    return s;
}

}  // namespace whirl::propeller

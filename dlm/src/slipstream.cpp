// Propeller slipstream factor w_kk (Rodden & Rose 1989, thesis Eq. 2.21 / 5.3) on the boxes in the wake.
#include "whirl/dlm/aero.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

namespace whirl::dlm {

double slipstreamFactor(double diameter_m, double delta_y_m, double thrust_over_q_m2) {
    const double S = 3.14159265358979323846 * diameter_m * diameter_m / 4.0;
    const double tqs = thrust_over_q_m2 / S;  // T / (q S)
    return 1.0 + diameter_m / delta_y_m * std::sqrt(1.0 + 1.0 / std::sqrt(1.0 + tqs)) * std::sqrt(2.0) * tqs / 2.0;
}

Eigen::VectorXd slipstreamPointFactors(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& strip_of_point,
                                       const std::vector<double>& strip_width, const std::vector<Slipstream>& slipstreams,
                                       const std::string& source, std::vector<double>* wkk) {
    Eigen::VectorXd f = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(points.size()));
    if (wkk) wkk->clear();
    for (std::size_t p = 0; p < slipstreams.size(); ++p) {
        const Slipstream& s = slipstreams[p];
        const auto key = [p](const char* field) { return fmt::format("slipstreams[{}].{}", p, field); };
        if (!(s.diameter_m > 0.0))
            throw InputError(source, 0, key("diameter_m"), "must be > 0", fmt::format("{}", s.diameter_m));
        if (!(s.thrust_over_q_m2 >= 0.0))
            throw InputError(source, 0, key("thrust_over_q_m2"), "must be >= 0", fmt::format("{}", s.thrust_over_q_m2));
        if (!(s.axis.norm() > 0.0)) throw InputError(source, 0, key("axis"), "must not be zero");
        if (s.delta_y_m < 0.0)
            throw InputError(source, 0, key("delta_y_m"), "must be >= 0 (0: from the boxes)", fmt::format("{}", s.delta_y_m));
        const Eigen::Vector3d a = s.axis.normalized();
        std::vector<int> inside;
        std::set<int> strips;
        double width = 0.0;
        for (std::size_t j = 0; j < points.size(); ++j) {
            const Eigen::Vector3d r = points[j] - s.hub;
            const double along = r.dot(a);
            if (along < 0.0 || (r - along * a).norm() > 0.5 * s.diameter_m) continue;
            inside.push_back(static_cast<int>(j));
            if (strips.insert(strip_of_point[j]).second) width += strip_width[static_cast<std::size_t>(strip_of_point[j])];
        }
        const double dy = s.delta_y_m > 0.0 ? s.delta_y_m : width;
        if (inside.empty() || !(dy > 0.0))
            throw InputError(source, 0, key("hub"), "no box lies in this propeller's slipstream",
                             fmt::format("hub ({}, {}, {}) m, D = {} m", s.hub.x(), s.hub.y(), s.hub.z(), s.diameter_m));
        const double w = slipstreamFactor(s.diameter_m, dy, s.thrust_over_q_m2);
        for (int j : inside) f(j) *= w;
        if (wkk) wkk->push_back(w);
    }
    return f;
}

Eigen::VectorXd slipstreamBoxFactors(const Lattice& lattice, const std::vector<Slipstream>& slipstreams,
                                     std::vector<double>* wkk) {
    // the boxes' load points and spanwise strips (surface, strip) with their widths across the flow
    std::vector<Eigen::Vector3d> points;
    std::vector<int> strip_of_box;
    std::vector<double> width;
    std::map<std::pair<int, int>, int> strip_index;
    for (int j = 0; j < lattice.size(); ++j) {
        const Box& b = lattice.box(j);
        points.push_back(b.load_point);
        const auto it = strip_index.emplace(std::make_pair(b.surface, b.strip), static_cast<int>(width.size()));
        if (it.second) {
            const Eigen::Vector3d d = b.dl_tip - b.dl_root;
            width.push_back(std::hypot(d.y(), d.z()));
        }
        strip_of_box.push_back(it.first->second);
    }
    return slipstreamPointFactors(points, strip_of_box, width, slipstreams, lattice.source(), wkk);
}

}  // namespace whirl::dlm

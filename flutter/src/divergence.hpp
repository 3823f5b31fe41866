// Static divergence on the static stiffness T(0) = K - A(V, 0) of the flutter equation (solver.hpp:
// findDivergencePoints), independent of the root tracking, and the structural modes that nothing holds.
// Private header of whirl_flutter.
#pragma once

#include "whirl/flutter/model.hpp"
#include "whirl/flutter/solver.hpp"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace whirl::flutter::detail {

using Warn = std::function<void(std::string)>;

// The real eigenvalues of the static stiffness T(0) at one speed: the sign of det T(0) as the product of the signs
// of those outside the zero band (complex pairs have a positive product), the number of negative ones, the real
// eigenvalue of smallest |lambda| (signed: its sign change is the direction of a divergence crossing) and its
// null vector. Divergence is a static phenomenon: the mass matrix takes no part.
struct StaticInertia {
    int sign = 1;
    int n_neg = 0;
    double min_abs = std::numeric_limits<double>::infinity();
    double nearest = 0.0;  // the real eigenvalue of smallest |lambda|
    VecXc null;
    bool held = false;
};

class StaticStiffness {
public:
    explicit StaticStiffness(const ModalModel& m);
    StaticInertia at(double V) const;

private:
    const ModalModel& m_;
    double band_ = 0.0;
};

// The divergence points of the static stiffness at the result's speeds `in` (st.at(V) for each of r.speeds).
std::vector<FlutterPoint> divergencePoints(const StaticStiffness& st, const std::vector<StaticInertia>& in, const FlutterResult& r,
                                           const SolverOptions& opt);

// Structural modes of zero frequency (rigid-body modes kept in a free structure) that nothing holds: neither the
// structure nor the aerodynamics or propellers give them static stiffness at any speed (phi^T T(0) phi within
// 1e-12 of the largest structural omega^2, phi mass-normalised). Their roots stay at s = 0, where the sign of sigma
// is round-off: the result says so (a 0 Hz "flutter" of such a mode is no finding).
void warnUnheldRigidModes(const ModalModel& model, const std::vector<double>& speeds, const FlutterResult& res, const Warn& warn);

// The static divergence points of the static stiffness replace the tracked branches' divergence crossings
// (the tracker sees a divergence only when it holds the real unstable root; the static stiffness never misses
// one). A branch unstable at the first speed keeps its tracked below_range point.
void mergeDivergence(const StaticStiffness& st, const std::vector<StaticInertia>& in, FlutterResult& res, const SolverOptions& opt,
                     const Warn& warn);

}  // namespace whirl::flutter::detail

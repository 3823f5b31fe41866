// Mode tracking over the speeds: the roots of all branches at each speed, continued from the previous speed
// and assigned one-to-one by MAC. Private header of whirl_flutter.
#pragma once

#include "flutter_system.hpp"
#include "refinement.hpp"

#include "whirl/flutter/model.hpp"
#include "whirl/flutter/solver.hpp"

#include <string>
#include <vector>

namespace whirl::flutter::detail {

class Tracker {
public:
    Tracker(const ModalModel& m, const SolverOptions& o, FlutterResult& res) : m_(m), o_(o), res_(res) {}

    // Roots of all branches at speed V, continuing from `prev` (predictions sPred): each refined from its
    // prediction, lost or doubly taken roots searched among all roots of the frozen problem (rescue), the roots
    // assigned to the branches by the tracking score (Hungarian), unstable real roots taken in.
    std::vector<Root> step(double V, const std::vector<Root>& prev, const std::vector<cdouble>& sPred);

    // Single branch at speed V from a given state (used by the crossing refinement).
    Root single(double V, const Root& from, cdouble sPred) const;

    // Initial roots at the first speed. The start-up problem is the g-method's frozen problem at the mean
    // structural frequency, whatever the method: it treats the terms that are affine in omega (gyroscopic
    // matrices, quasi-steady Houbolt-Reed) exactly, as A0 + s A1, and the general terms (tabulated TMs, airframe
    // Q(k)) to first order about that frequency: so a strongly gyroscopic rotor (J Omega omega > K) starts from
    // its true in-vacuo whirl modes instead of the non-oscillatory roots that freezing i omega G at a mean
    // frequency would give. Of the 2n roots the n with the largest frequency are taken (non-oscillatory ones by
    // largest real part, so a divergent root is kept rather than its stable partner), assigned to the structural
    // modes by MAC, then refined by the method.
    std::vector<Root> start(double V);

    // A warning of the result: logged, counted and kept.
    void warn(std::string msg);

private:
    // A mode that has become non-oscillatory has two real roots; the tracker must hold the unstable one.
    // The real roots of either method are the real eigenvalues of the frozen problem at omega = 0: any such
    // root with sigma above the neutral band that no branch holds replaces the stable real root of the branch
    // whose shape it matches best (MAC >= 0.5). (The divergence points themselves come from the static
    // stiffness, findDivergencePoints, which does not depend on the tracking.)
    void takeUnstableRealRoots(const FlutterSystem& sys, std::vector<Root>& roots) const;
    // A branch's root lost or taken twice: the best-scoring root of all roots of the frozen problem that
    // converges and no other branch holds.
    void rescue(const FlutterSystem& sys, std::size_t j, const std::vector<Root>& prev, const std::vector<cdouble>& sPred,
                std::vector<Root>& out, std::vector<char>& bad);

    const ModalModel& m_;
    const SolverOptions& o_;
    FlutterResult& res_;
};

// The prediction of branch j at speed Vnext = speeds[i + 1]: s linearly extrapolated in V from the last two speeds.
cdouble predict(const ModeBranch& b, const std::vector<Root>& last, std::size_t j, double Vnext,
                const std::vector<double>& speeds, std::size_t i);

}  // namespace whirl::flutter::detail

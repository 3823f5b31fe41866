// The multibody system of the prescribed-hub propeller and its free states (propeller_system.hpp).
// SimTK translation unit: no Eigen here.
#include "propeller_system.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

PropellerSystem::PropellerSystem(const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set,
                                 const std::vector<int>& blades, const HubMotion& hm, const std::vector<double>& eta_ref,
                                 const std::vector<double>& alpha_ref, const std::vector<double>& vi,
                                 const ChainBladeData* chain_data) {
    const bool mirror = p.rotation == RotationSense::PlusX;
    Body::Rigid massless(MassProperties(0, SimTK::Vec3(0), Inertia(0)));
    carrier = MobilizedBody::Bushing(matter.Ground(), Transform(), massless, Transform());
    motion = new CarrierMotion(matter, carrier, hm, mirror);
    Motion::Custom(carrier, motion);
    prop = std::make_unique<PropellerAssembly>(matter, forces, carrier, Transform(), p, d, set, blades, eta_ref, alpha_ref, vi,
                                               chain_data, motion);
    state = system.realizeTopology();
    if (chain_data) prop->initState(state, eta_ref);
}

FreeStates freeStates(const PropellerSystem& b, double joint_unit, double omega) {
    const State& s = b.state;
    const SubsystemIndex ms = b.matter.getMySubsystemIndex(), fs = b.forces.getMySubsystemIndex();
    const int yq = s.getQStart() + s.getQStart(ms), yu = s.getUStart() + s.getUStart(ms), yz = s.getZStart() + s.getZStart(fs);
    FreeStates f;
    auto add = [&](int y, bool scaled) {
        f.y.push_back(y);
        f.ref.push_back(scaled ? s.getY()[y] : 0.0);
        f.unit.push_back(scaled ? joint_unit : 1.0);
    };
    for (const auto& c : b.prop->chain) {
        double qmax = 0;
        for (const auto& j : c->joints())
            for (int a = 0; a < j.getNumQ(s); ++a) {
                add(yq + j.getFirstQIndex(s) + a, true);
                qmax = std::max(qmax, std::abs(f.ref.back()));
            }
        f.typ.resize(f.y.size(), qmax / joint_unit);
        for (const auto& j : c->joints())
            for (int a = 0; a < j.getNumU(s); ++a) add(yu + j.getFirstUIndex(s) + a, true);
        f.typ.resize(f.y.size(), std::abs(omega) * qmax / joint_unit);
    }
    for (const auto* bf : b.prop->force)
        for (int k = 0; k < bf->numZ(); ++k) add(yz + bf->firstZ() + k, false);
    f.typ.resize(f.y.size(), 0.0);
    // every free entry exactly once: all of Y but the carrier's and the hub's q and u
    const int n_free = s.getNY() - b.carrier.getNumQ(s) - b.carrier.getNumU(s) - b.prop->hub.getNumQ(s) - b.prop->hub.getNumU(s);
    std::vector<int> sorted = f.y;
    std::sort(sorted.begin(), sorted.end());
    if (static_cast<int>(f.y.size()) != n_free || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        throw Error(fmt::format("the blade states: {} found of the System's {} free ones", f.y.size(), n_free));
    const int nb = static_cast<int>(b.prop->chain.empty() ? b.prop->force.size() : b.prop->chain.size());
    const int n = static_cast<int>(f.y.size());
    f.blocks = nb > 0 && n % nb == 0 ? nb : 1;  // (1: one dense block, CVODE's own Jacobian)
    f.block = n / f.blocks;
    return f;
}

}  // namespace whirl::sim

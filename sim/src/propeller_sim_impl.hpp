// PropellerSimulation's state (private header of whirl_sim; SimTK types, never include next to Eigen), shared by the
// files that implement it: propeller_sim.cpp (the facade), steady_state.cpp, simulate.cpp, linearize.cpp.
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include "hub_motion_sim.hpp"
#include "propeller_system.hpp"
#include "whirl/sim/chain_blade.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {

// The steady state and what the runs start from: computed once (PropellerSimulation::steady), never changed
// afterwards, so that concurrent simulate(), linearize() and calcFrozenStaticLoads() calls read it without a lock.
struct PropellerSimulation::Steady {
    SteadyState state;              // what solveSteady() returns
    std::vector<double> eta;        // modal: modal coordinates; chain: joint angles
    std::vector<double> alpha;      // steady angle of attack per strip (reference of the unsteady-lift states)
    std::vector<double> vi;         // Inflow::Momentum: frozen induced axial velocity per strip (m/s); else empty
};

struct PropellerSimulation::Impl {
    PropellerDefinition prop;
    SimSettings set;
    ModalBladeData data;
    std::unique_ptr<ChainBladeData> chain;  // BladeModel::Chain
    // the steady state: set once under steady_mutex (PropellerSimulation::steady), immutable afterwards
    std::shared_ptr<const Steady> steady;
    std::mutex steady_mutex;
    Steady calcSteady() const;  // steady_state.cpp
    // the blades `blades` in one System under the hub motion hm, from the steady state st
    std::unique_ptr<PropellerSystem> makeSystem(const std::vector<int>& blades, const HubMotion& hm, const Steady& st) const {
        return std::make_unique<PropellerSystem>(prop, data, set, blades, hm, st.eta, st.alpha, st.vi, chain.get());
    }
    std::vector<int> allBlades() const {
        std::vector<int> all(prop.n_blades);
        for (int k = 0; k < prop.n_blades; ++k) all[k] = k;
        return all;
    }
    // plus_x is simulated as the mirror image: loads back to the real propeller
    void mirrorLoads(std::array<double, 6>& l) const {
        if (prop.rotation == RotationSense::PlusX)
            for (int j = 0; j < 6; ++j) l[j] *= kMirror[j];
    }
};

}  // namespace whirl::sim

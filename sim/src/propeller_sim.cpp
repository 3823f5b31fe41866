// The Simbody propeller model: PropellerSimulation's facade (whirl/sim/propeller_sim.hpp). SimTK translation unit: no
// Eigen here.
//
//   Ground --Bushing (6 DOF, Motion::Custom at position level: the hub motion)--> carrier
//   carrier --Pin about x_P (Motion::Custom: q = -Omega t)--> hub
//   hub --Weld (blade frame B_k at azimuth 2 pi k / N)--> blade root body k (rigid blade mass properties)
//   Force::Custom per blade: strip aerodynamics and, for modal blades, the modal coordinates as z states.
//   Chain blades instead: hub --Gimbal--> segment 0 --Gimbal--> ... (chain_blade.cpp, chain_blade.hpp).
// With the hub motion prescribed the blades are dynamically independent: each blade may be simulated in its
// own System (in parallel) and the hub loads are summed.
//
// One concept per file:
//   hub_motion.cpp, hub_motion_sim.hpp    the hub motion and its prescribed motions in Simbody
//   blade_force.{hpp,cpp}                 the blade force element (strips, modal equations; its state in the State)
//   propeller_assembly.{hpp,cpp}          hub and blades on any carrier body
//   propeller_system.{hpp,cpp}            the System on a prescribed carrier, its free states
//   steady_state.cpp, momentum_inflow.*   the steady state, the momentum inflow
//   cvode_run.{hpp,cpp}                   the CVODE (BDF) run
//   stepping.{hpp,cpp}, simulate.cpp      stepping and sampling, the blade groups of simulate()
//   linearize.cpp                         the periodic linearisation
//   propeller_sim_impl.hpp                this class's state, shared by those files
#include "whirl/sim/propeller_sim.hpp"

#include <cmath>
#include <mutex>

#include <fmt/format.h>

#include "propeller_sim_impl.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

const PropellerSimulation::Steady& PropellerSimulation::steady() const {
    std::lock_guard<std::mutex> lock(impl_->steady_mutex);
    if (!impl_->steady) impl_->steady = std::make_shared<const Steady>(impl_->calcSteady());
    return *impl_->steady;
}

PropellerSimulation::PropellerSimulation(const PropellerDefinition& prop, const SimSettings& settings)
    : impl_(std::make_unique<Impl>()) {
    fields::checkRanges(settings, "simulation settings");  // the ranges declared in SimSettings::fields
    if (prop.n_blades < 1) throw Error("the propeller needs at least one blade");
    if (!(std::abs(settings.pitch_075) < 80 * kDegToRad))
        throw Error(fmt::format("blade pitch at 0.75 R must lie within +-80 deg (got {:.2f} deg)", settings.pitch_075 * kRadToDeg));
    if (settings.unsteady_lift && settings.blades == BladeModel::Chain)
        throw Error("the unsteady-lift option is implemented for rigid and modal blades, not for chain blades");
    if (settings.inflow == Inflow::Momentum && settings.blades == BladeModel::Chain)
        throw Error("the momentum-inflow option is implemented for rigid and modal blades, not for chain blades");
    if (settings.inflow == Inflow::Momentum && !(settings.v >= 0))
        throw Error(fmt::format("momentum inflow needs a flight speed >= 0 (got {:g} m/s)", settings.v));
    impl_->prop = prop;
    impl_->set = settings;
    const int n = settings.blades == BladeModel::Modal ? settings.n_modes : 0;
    impl_->data = buildModalBlade(prop.blade, prop.aero, prop.collectiveFor(settings.pitch_075), prop.omega, n);
    if (settings.blades == BladeModel::Chain) impl_->chain = std::make_unique<ChainBladeData>(prepareChainBlade(prop, settings));
}

PropellerSimulation::~PropellerSimulation() = default;
const SimSettings& PropellerSimulation::settings() const { return impl_->set; }
double PropellerSimulation::bladesPolarInertia() const { return impl_->prop.n_blades * impl_->data.inertia[2][2]; }
const PropellerDefinition& PropellerSimulation::propeller() const { return impl_->prop; }

SteadyState PropellerSimulation::solveSteady() const { return steady().state; }

std::array<double, 6> PropellerSimulation::calcFrozenStaticLoads(const std::array<double, 6>& q, int n_azimuth) const {
    const Impl& m = *impl_;
    const Steady& st = steady();
    if (n_azimuth < 1) throw Error("calcFrozenStaticLoads: need n_azimuth >= 1");
    HubMotion hm;
    hm.eval = [q](double, double qq[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) {
            qq[i] = q[i];
            qd[i] = qdd[i] = 0;
        }
    };
    const std::unique_ptr<PropellerSystem> sys = m.makeSystem(m.allBlades(), hm, st);
    PropellerSystem& b = *sys;
    std::array<double, 6> avg{};
    const double passage = 2 * Pi / (m.prop.n_blades * m.prop.omega);
    for (int i = 0; i < n_azimuth; ++i) {
        b.state.setTime(passage * i / n_azimuth);
        b.system.prescribe(b.state);
        b.system.realize(b.state, Stage::Acceleration);
        const auto l = b.hubLoads(b.state);
        for (int j = 0; j < 6; ++j) avg[j] += l[j] / n_azimuth;
    }
    m.mirrorLoads(avg);
    return avg;
}

}  // namespace whirl::sim

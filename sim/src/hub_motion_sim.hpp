// The prescribed motions of the Simbody propeller (private header of whirl_sim; SimTK types, never include next to
// Eigen): the carrier (hub) motion of a HubMotion on the carrier's Bushing, the constant spin of the hub, and the body
// accelerations that the prescribed motion implies.
#pragma once

#include <Simbody.h>

#include "whirl/sim/hub_motion.hpp"

namespace whirl::sim {

// mirror map of the hub DOFs / loads for the opposite rotation sense (reflection z -> -z of P):
// polar vectors (x, y, z) -> (x, y, -z); pseudo-vectors (phi, theta, psi) -> (-phi, -theta, psi)
constexpr double kMirror[6] = {1, 1, -1, -1, -1, 1};

// The hub motion on the carrier's Bushing, q = [qx, qy, qz (body-fixed x-y-z angles), px, py, pz]; hub DOFs
// [x, y, z, phi, theta, psi] (mirrored for the opposite rotation sense). Its State holds:
//  * the smooth piece of the motion (HubMotion::breaks) that the integrator is in, a discrete variable (-1:
//    HubMotion::eval); setting it invalidates Stage::Time, so everything realized with the previous piece is
//    computed anew;
//  * the body accelerations of a System whose mobilities are all prescribed (this carrier motion, the hub's spin, the
//    blades' welds), a lazy cache entry: they depend on the time (and the piece) alone, so the blade forces of one
//    System share one evaluation per time (getBodyAccelerations).
class CarrierMotion : public SimTK::Motion::Custom::Implementation {
public:
    // carrier: the Bushing this motion is given to (Motion::Custom(carrier, this))
    CarrierMotion(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& carrier, HubMotion m, bool mirror);
    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override { fill(s, q, 0); }
    void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qd) const override { fill(s, qd, 1); }
    void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdd) const override { fill(s, qdd, 2); }
    void realizeTopology(SimTK::State& s) const override;

    // integrate the smooth piece k of the motion next (HubMotion::breaks; ignored for a motion without pieces). Only
    // changed at a break, where both pieces agree in position and velocity.
    void setPiece(SimTK::State& s, int k) const;
    // A_GB of every body (SimbodyMatterSubsystem::calcBodyAccelerationFromUDot with the carrier's prescribed udot, the
    // other udot zero): valid for the bodies that the prescribed mobilities alone move (all but chain segments);
    // needs Stage::Velocity
    const SimTK::Vector_<SimTK::SpatialVec>& getBodyAccelerations(const SimTK::State& s) const;
    const HubMotion& motion() const { return m_; }

private:
    struct Accelerations {
        SimTK::Vector udot;
        SimTK::Vector_<SimTK::SpatialVec> A_GB;
    };
    int getPiece(const SimTK::State& s) const;
    void fill(const SimTK::State& s, SimTK::Real* out, int which) const;

    const SimTK::SimbodyMatterSubsystem& matter_;
    // the carrier by its index, not a MobilizedBody handle: handles are reference counted, and one held by the
    // carrier's own Motion would keep the carrier (and the System's bodies) alive after the System is gone
    SimTK::MobilizedBodyIndex carrier_;
    HubMotion m_;
    bool mirror_;
    mutable SimTK::DiscreteVariableIndex piece_;  // set in realizeTopology (Simbody's const topology realization)
    mutable SimTK::CacheEntryIndex acc_;
};

// The hub's spin q = q0 + rate t on its Pin.
class SpinMotion : public SimTK::Motion::Custom::Implementation {
public:
    SpinMotion(double rate, double q0) : rate_(rate), q0_(q0) {}
    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = q0_ + rate_ * s.getTime(); }
    void calcPrescribedPositionDot(const SimTK::State&, int, SimTK::Real* qd) const override { qd[0] = rate_; }
    void calcPrescribedPositionDotDot(const SimTK::State&, int, SimTK::Real* qdd) const override { qdd[0] = 0; }

private:
    double rate_, q0_;
};

}  // namespace whirl::sim

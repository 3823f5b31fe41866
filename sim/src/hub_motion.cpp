// The hub motion: HubMotion's motions (whirl/sim/hub_motion.hpp) and their Simbody side, the prescribed motions of the
// carrier and the hub (hub_motion_sim.hpp). SimTK translation unit: no Eigen here.
#include "hub_motion_sim.hpp"

#include <cmath>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {

HubMotion HubMotion::none() {
    HubMotion m;
    m.eval = [](double, double q[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) q[i] = qd[i] = qdd[i] = 0;
    };
    return m;
}

HubMotion HubMotion::raisedCosine(int dof, double A, double T, double t0) {
    if (dof < 0 || dof > 5) throw Error("hub DOF must be 0..5");
    HubMotion m;
    const double w = 2 * kPi / T;
    // piece 1 (t0 <= t <= t0 + T): the cosine; pieces 0 and 2: at rest
    m.evalPiece = [=](double t, int piece, double q[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) q[i] = qd[i] = qdd[i] = 0;
        if (piece != 1) return;
        const double s = t - t0;
        q[dof] = 0.5 * A * (1 - std::cos(w * s));
        qd[dof] = 0.5 * A * w * std::sin(w * s);
        qdd[dof] = 0.5 * A * w * w * std::cos(w * s);
    };
    m.breaks = {t0, t0 + T};
    m.eval = [=, f = m.evalPiece](double t, double q[6], double qd[6], double qdd[6]) {
        const double s = t - t0;
        f(t, s <= 0 || s >= T ? 0 : 1, q, qd, qdd);
    };
    return m;
}

HubMotion HubMotion::harmonic(const std::array<double, 6>& amp, const std::array<double, 6>& f,
                              const std::array<double, 6>& ph) {
    HubMotion m;
    m.eval = [=](double t, double q[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) {
            const double w = 2 * kPi * f[i], a = w * t + ph[i];
            q[i] = amp[i] * std::sin(a);
            qd[i] = amp[i] * w * std::cos(a);
            qdd[i] = -amp[i] * w * w * std::sin(a);
        }
    };
    return m;
}

// ---- CarrierMotion -----------------------------------------------------------------------------
CarrierMotion::CarrierMotion(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& carrier, HubMotion m,
                             bool mirror)
    : matter_(matter), carrier_(carrier.getMobilizedBodyIndex()), m_(std::move(m)), mirror_(mirror) {}

void CarrierMotion::realizeTopology(SimTK::State& s) const {
    piece_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Time, new SimTK::Value<int>(-1));
    acc_ = matter_.allocateLazyCacheEntry(s, SimTK::Stage::Time, new SimTK::Value<Accelerations>());
}

void CarrierMotion::setPiece(SimTK::State& s, int k) const {
    SimTK::Value<int>::updDowncast(matter_.updDiscreteVariable(s, piece_)) = m_.evalPiece ? k : -1;
}

int CarrierMotion::getPiece(const SimTK::State& s) const {
    return SimTK::Value<int>::downcast(matter_.getDiscreteVariable(s, piece_));
}

void CarrierMotion::fill(const SimTK::State& s, SimTK::Real* out, int which) const {
    double q[6], qd[6], qdd[6];
    const int piece = m_.evalPiece ? getPiece(s) : -1;
    if (piece >= 0)
        m_.evalPiece(s.getTime(), piece, q, qd, qdd);
    else
        m_.eval(s.getTime(), q, qd, qdd);
    const double* v = which == 0 ? q : which == 1 ? qd : qdd;
    for (int i = 0; i < 6; ++i) {
        const double x = mirror_ ? kMirror[i] * v[i] : v[i];
        out[i < 3 ? i + 3 : i - 3] = x;  // translations -> q[3..5], rotations -> q[0..2]
    }
}

const SimTK::Vector_<SimTK::SpatialVec>& CarrierMotion::getBodyAccelerations(const SimTK::State& s) const {
    if (!matter_.isCacheValueRealized(s, acc_)) {
        Accelerations& a = SimTK::Value<Accelerations>::updDowncast(matter_.updCacheEntry(s, acc_)).upd();
        a.udot.resize(matter_.getNU(s));
        a.udot = 0.0;
        double qdd[6];
        fill(s, qdd, 2);
        const int u0 = matter_.getMobilizedBody(carrier_).getFirstUIndex(s);
        for (int i = 0; i < 6; ++i) a.udot[u0 + i] = qdd[i];
        matter_.calcBodyAccelerationFromUDot(s, a.udot, a.A_GB);
        matter_.markCacheValueRealized(s, acc_);
    }
    return SimTK::Value<Accelerations>::downcast(matter_.getCacheEntry(s, acc_)).get().A_GB;
}

}  // namespace whirl::sim

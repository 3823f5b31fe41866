// The Simbody propeller assembly (private header of whirl_sim; SimTK types, never include next to Eigen):
// prescribed motions, the blade force element (strip aerodynamics + modal coordinates) and the propeller
// (hub on a spin joint + blades) attached to any carrier body. Used by the prescribed-hub propeller
// (propeller_sim.cpp) and by models whose carrier is free (e.g. the time-domain pylon).
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "chain_blade_sim.hpp"
#include "whirl/error.hpp"
#include "whirl/sim/aero.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

namespace whirl::sim {
using namespace SimTK;  // inside namespace whirl::sim only (SimTK's operators must not reach fmt)

// mirror map of the hub DOFs / loads for the opposite rotation sense (reflection z -> -z of P):
// polar vectors (x, y, z) -> (x, y, -z); pseudo-vectors (phi, theta, psi) -> (-phi, -theta, psi)
constexpr double kMirror[6] = {1, 1, -1, -1, -1, 1};

inline SimTK::Vec3 toSim(const whirl::sim::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

// ---- prescribed motions ----------------------------------------------------------------------
// Bushing q = [qx, qy, qz (body-fixed x-y-z angles), px, py, pz]; hub DOFs [x, y, z, phi, theta, psi].
class CarrierMotion : public Motion::Custom::Implementation {
public:
    CarrierMotion(HubMotion m, bool mirror) : m_(std::move(m)), mirror_(mirror) {}
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int nq, Real* q) const override { fill(s.getTime(), q, 0); }
    void calcPrescribedPositionDot(const State& s, int nq, Real* qd) const override { fill(s.getTime(), qd, 1); }
    void calcPrescribedPositionDotDot(const State& s, int nq, Real* qdd) const override { fill(s.getTime(), qdd, 2); }
    void hubAcc(double t, double qdd_bushing[6]) const { fill(t, qdd_bushing, 2); }
    // the smooth piece of the motion the integrator is in (HubMotion::breaks); -1: HubMotion::eval. Set between
    // steps by the integrating loop, which owns the System (one per thread); changing it invalidates nothing,
    // so it is only changed at a break, where both pieces agree in position and velocity.
    void setPiece(int k) { piece_ = m_.evalPiece ? k : -1; }
    const HubMotion& motion() const { return m_; }

private:
    void fill(double t, Real* out, int which) const {
        double q[6], qd[6], qdd[6];
        if (piece_ >= 0)
            m_.evalPiece(t, piece_, q, qd, qdd);
        else
            m_.eval(t, q, qd, qdd);
        const double* v = which == 0 ? q : which == 1 ? qd : qdd;
        for (int i = 0; i < 6; ++i) {
            const double x = mirror_ ? kMirror[i] * v[i] : v[i];
            out[i < 3 ? i + 3 : i - 3] = x;  // translations -> q[3..5], rotations -> q[0..2]
        }
    }
    HubMotion m_;
    bool mirror_;
    int piece_ = -1;
};

class SpinMotion : public Motion::Custom::Implementation {
public:
    SpinMotion(double rate, double q0) : rate_(rate), q0_(q0) {}
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int, Real* q) const override { q[0] = q0_ + rate_ * s.getTime(); }
    void calcPrescribedPositionDot(const State&, int, Real* qd) const override { qd[0] = rate_; }
    void calcPrescribedPositionDotDot(const State&, int, Real* qdd) const override { qdd[0] = 0; }

private:
    double rate_, q0_;
};

// Body accelerations of a System whose mobilities are all prescribed (carrier motion, spin, welds): they
// depend on the time alone, so the blade forces of one System share one evaluation per time.
struct PrescribedAccelerations {
    double t = std::nan("");
    Vector udot;
    Vector_<SpatialVec> A_GB;
};

// ---- one blade: strip aerodynamics + modal coordinates ---------------------------------------
class BladeForce : public Force::Custom::Implementation {
public:
    // carrier/motion: the prescribed carrier, needed by modal blades for the root accelerations (all
    // mobilities prescribed); nullptr for a free carrier, which only rigid blades support.
    BladeForce(GeneralForceSubsystem& forces, const SimbodyMatterSubsystem& matter, const MobilizedBody& root,
               const MobilizedBody* carrier, const CarrierMotion* motion, const ModalBladeData& data,
               const AeroDefinition& aero, const SimSettings& set, std::vector<double> eta_ref)
        : forces_(forces), matter_(matter), root_(root), carrier_(carrier ? *carrier : MobilizedBody()), motion_(motion),
          d_(data), aero_(aero), set_(set), eta_ref_(std::move(eta_ref)) {
        if (d_.n_modes > 0 && !motion_)
            throw Error("modal blades need a prescribed carrier motion (use rigid or chain blades on a free carrier)");
    }

    void realizeTopology(State& s) const override {
        const int n = d_.n_modes, nl = nLag();
        if (n + nl > 0) {
            zstart_ = forces_.allocateZ(s, Vector(2 * n + nl, 0.0));
            cache_ = forces_.allocateLazyCacheEntry(s, Stage::Velocity, new Value<Vector>(Vector(n + nl, 0.0)));
        }
    }
    int nLag() const { return set_.unsteady_lift ? 2 * static_cast<int>(d_.strips.size()) : 0; }
    bool hasStates() const { return d_.n_modes + nLag() > 0; }
    // the force's z states (modal coordinates, their rates, lag states): numZ() entries from firstZ() of the
    // GeneralForceSubsystem's z (after realizeTopology)
    int firstZ() const { return hasStates() ? static_cast<int>(zstart_) : 0; }
    int numZ() const { return 2 * d_.n_modes + nLag(); }
    // steady angle of attack of each strip: reference of the lag states
    void setAlphaRef(std::vector<double> a) { alpha_ref_ = std::move(a); }
    // Inflow::Momentum: the frozen induced axial velocity v_i of each strip (m/s, fixed in the blade frame
    // B along e3 = -x of the hub, i.e. the air the strip sees moves at V + v_i along the rotor axis);
    // PropellerSimulation::solveSteady computes them (SteadyState::strips[i].induced_velocity). Empty: none.
    // With SimSettings::inflow == Momentum they must be set (one per strip) before the force is evaluated.
    void setInducedVelocity(std::vector<double> vi) {
        if (!vi.empty() && vi.size() != d_.strips.size())
            throw Error("momentum inflow: one induced velocity per aerodynamic strip is needed");
        vi_ = std::move(vi);
    }
    const std::vector<double>& inducedVelocity() const { return vi_; }
    // lag angles a_i of the unsteady lift from the z states (2 per strip)
    void getLag(const State& s, std::vector<double>& lag) const {
        const int nl = nLag(), n = d_.n_modes;
        lag.assign(nl, 0.0);
        if (nl == 0) return;
        const Vector& z = forces_.getZ(s);
        for (int i = 0; i < nl; ++i) lag[i] = (alpha_ref_.empty() ? 0.0 : alpha_ref_[i / 2]) + set_.alpha_unit * z[zstart_ + 2 * n + i];
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

    // elastic coordinates from the z states
    void getEta(const State& s, std::vector<double>& eta, std::vector<double>& etad) const {
        const int n = d_.n_modes;
        eta.assign(n, 0.0);
        etad.assign(n, 0.0);
        if (n == 0) return;
        const Vector& z = forces_.getZ(s);
        for (int k = 0; k < n; ++k) {
            eta[k] = eta_ref_[k] + set_.eta_unit * z[zstart_ + k];
            etad[k] = set_.eta_unit * z[zstart_ + n + k];
        }
    }

    struct Eval {
        SimTK::Vec3 F, M;             // loads on the root body about its origin, in B
        std::vector<double> etadd;    // modal accelerations
        std::vector<double> lagdot;   // lag-state derivatives (unsteady lift)
        std::vector<StripState> strips;
    };

    // Everything at one state; with eta/etad given explicitly (steady-state solver) or from z. lag: the lag
    // angles of the unsteady lift (nullptr: quasi-steady, as in the steady state where a_i = alpha).
    Eval evaluate(const State& s, const std::vector<double>& eta, const std::vector<double>& etad, bool want_strips,
                  const std::vector<double>* lag = nullptr) const {
        const int n = d_.n_modes;
        if (set_.inflow == Inflow::Momentum && vi_.size() != d_.strips.size())
            throw Error("momentum inflow: the blade's induced velocities have not been set (BladeForce::setInducedVelocity; "
                        "PropellerSimulation::solveSteady computes them)");
        Eval ev;
        const Transform& X_GB = root_.getBodyTransform(s);
        const SpatialVec& V_GB = root_.getBodyVelocity(s);
        const Rotation& R = X_GB.R();
        const SimTK::Vec3 w = ~R * V_GB[0];      // angular velocity, B
        const SimTK::Vec3 v0 = ~R * V_GB[1];     // velocity of the B origin, B
        const SimTK::Vec3 vair = ~R * SimTK::Vec3(-set_.v, 0, 0);
        ev.F = SimTK::Vec3(0);
        ev.M = SimTK::Vec3(0);
        std::vector<double> fgen(n, 0.0);
        if (lag) ev.lagdot.assign(lag->size(), 0.0);
        for (std::size_t si = 0; si < d_.strips.size(); ++si) {
            const auto& st = d_.strips[si];
            SimTK::Vec3 p = toSim(st.p0), pd(0), th(0);
            for (int k = 0; k < n; ++k) {
                const SimTK::Vec3 uk = toSim(st.u[k]) + cross(toSim(st.th[k]), toSim(st.ac));
                p += uk * eta[k];
                pd += uk * etad[k];
                th += toSim(st.th[k]) * eta[k];
            }
            const SimTK::Vec3 s1 = toSim(st.s1) + cross(th, toSim(st.s1));
            const SimTK::Vec3 s2 = toSim(st.s2) + cross(th, toSim(st.s2));
            const SimTK::Vec3 s3 = toSim(st.s3) + cross(th, toSim(st.s3));
            const SimTK::Vec3 vp = v0 + cross(w, p) + pd;
            SimTK::Vec3 wrel = vair - vp;
            if (!vi_.empty()) wrel[2] += vi_[si];  // frozen induced inflow along e3 = -x of the hub
            StripForce sf{};
            double alpha_eff = 0;
            const double* alpha_lift = nullptr;
            if (lag) {  // Jones-Wagner: C_L from the effective angle, lag states driven by the current angle
                const double w2 = dot(wrel, s2), w3 = dot(wrel, s3);
                const double alpha_qs = std::atan2(-w3, -w2), W = std::sqrt(w2 * w2 + w3 * w3);
                const double a[2] = {(*lag)[2 * si], (*lag)[2 * si + 1]};
                alpha_eff = JonesWagner::effectiveAlpha(alpha_qs, a);
                alpha_lift = &alpha_eff;
                JonesWagner::derivatives(alpha_qs, W, 0.5 * st.geom.chord, a, &ev.lagdot[2 * si]);
            }
            if (set_.rho > 0)
                sf = calcStripForce(aero_, set_.rho, st.geom.chord, st.geom.width, {wrel[0], wrel[1], wrel[2]},
                                    {s1[0], s1[1], s1[2]}, {s2[0], s2[1], s2[2]}, {s3[0], s3[1], s3[2]}, alpha_lift);
            const SimTK::Vec3 F = toSim(sf.force);
            ev.F += F;
            ev.M += cross(p, F);
            for (int k = 0; k < n; ++k) fgen[k] += dot(F, toSim(st.u[k]) + cross(toSim(st.th[k]), toSim(st.ac)));
            if (want_strips)  // axial force along the rotor axis +x of the hub = -e3
                ev.strips.push_back({st.geom.r, sf.alpha, sf.cl, sf.cd, sf.at_cl_max, vi_.empty() ? 0.0 : vi_[si], -F[2]});
        }
        if (n == 0) return ev;
        // root-frame accelerations from the prescribed motion (all mobilities are prescribed)
        PrescribedAccelerations& pa = shared_acc_ ? *shared_acc_ : own_acc_;
        if (!(pa.t == s.getTime())) {
            pa.udot.resize(matter_.getNU(s));
            pa.udot = 0.0;
            double qdd[6];
            motion_->hubAcc(s.getTime(), qdd);
            const int u0 = carrier_.getFirstUIndex(s);
            for (int i = 0; i < 6; ++i) pa.udot[u0 + i] = qdd[i];
            matter_.calcBodyAccelerationFromUDot(s, pa.udot, pa.A_GB);
            pa.t = s.getTime();
        }
        const Vector_<SpatialVec>& A_GB = pa.A_GB;
        const SimTK::Vec3 al = ~R * A_GB[root_.getMobilizedBodyIndex()][0];
        const SimTK::Vec3 a0 = ~R * A_GB[root_.getMobilizedBodyIndex()][1];
        const Mat33 Wx = crossMat(w), Ax = crossMat(al);
        const Mat33 B = Ax + Wx * Wx;
        ev.etadd.assign(n, 0.0);
        for (int k = 0; k < n; ++k) {
            double acc = fgen[k] - dot(toSim(d_.S[k]), a0);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) acc -= B[i][j] * d_.Q[k][i][j];
            for (int j = 0; j < n; ++j) acc -= d_.K[k * n + j] * eta[j] + (d_.G[k * n + j] + d_.D[k * n + j]) * etad[j];
            ev.etadd[k] = acc;
        }
        // elastic part of the root loads: -int rho a_el and its moment (first order in eta)
        for (int k = 0; k < n; ++k) {
            const SimTK::Vec3 S = toSim(d_.S[k]);
            Mat33 Q;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) Q[i][j] = d_.Q[k][i][j];
            // acceleration operator on psi_k: etadd I + 2 etad [w]x + eta B
            const Mat33 A = ev.etadd[k] * Mat33(1) + 2 * etad[k] * Wx + eta[k] * B;
            ev.F -= A * S;
            // int rho p0 x (A psi) : eps_abc A_cd Q_db
            SimTK::Vec3 m1(0), m2(0);
            const Mat33 AQ = A * Q;   // (A Q)_cb = A_cd Q_db
            const Mat33 BQt = B * ~Q;  // (B Q^T)_cb = B_cd Q_bd
            for (int a = 0; a < 3; ++a) {
                const int b = (a + 1) % 3, c = (a + 2) % 3;
                m1[a] = AQ[c][b] - AQ[b][c];
                m2[a] = BQt[c][b] - BQt[b][c];
            }
            // int rho psi x (a0 + B p0) eta: S x a0 + eps_abc B_cd Q_bd
            ev.M -= m1 + eta[k] * (cross(S, a0) + m2);
        }
        return ev;
    }

    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector&) const override {
        std::vector<double>&eta = eta_s_, &etad = etad_s_, &lag = lag_s_;  // reused: no allocation per evaluation
        getEta(s, eta, etad);
        getLag(s, lag);
        const Eval ev = evaluate(s, eta, etad, false, nLag() > 0 ? &lag : nullptr);
        const Rotation& R = root_.getBodyTransform(s).R();
        bodyForces[root_.getMobilizedBodyIndex()] += SpatialVec(R * ev.M, R * ev.F);
        if (hasStates()) {
            Vector& c = Value<Vector>::updDowncast(forces_.updCacheEntry(s, cache_)).upd();
            for (int k = 0; k < d_.n_modes; ++k) c[k] = ev.etadd[k];
            for (int i = 0; i < nLag(); ++i) c[d_.n_modes + i] = ev.lagdot[i];
            forces_.markCacheValueRealized(s, cache_);
        }
    }

    void realizeAcceleration(const State& s) const override {
        const int n = d_.n_modes, nl = nLag();
        if (n + nl == 0) return;
        const Vector& c = Value<Vector>::downcast(forces_.getCacheEntry(s, cache_)).get();
        const Vector& z = forces_.getZ(s);
        Vector& zd = forces_.updZDot(s);
        for (int k = 0; k < n; ++k) {
            zd[zstart_ + k] = z[zstart_ + n + k];
            zd[zstart_ + n + k] = c[k] / set_.eta_unit;
        }
        for (int i = 0; i < nl; ++i) zd[zstart_ + 2 * n + i] = c[n + i] / set_.alpha_unit;
    }

    const ModalBladeData& data() const { return d_; }

private:
    GeneralForceSubsystem& forces_;
    const SimbodyMatterSubsystem& matter_;
    MobilizedBody root_, carrier_;
    const CarrierMotion* motion_;
    // prescribed-motion accelerations: shared by the blades of one System (one System is used by one thread)
    mutable PrescribedAccelerations own_acc_;
    mutable std::vector<double> eta_s_, etad_s_, lag_s_;  // calcForce scratch
    std::shared_ptr<PrescribedAccelerations> shared_acc_;

public:
    void shareAccelerations(std::shared_ptr<PrescribedAccelerations> a) { shared_acc_ = std::move(a); }
    // the prescribed motion changed at the current time (CarrierMotion::setPiece): evaluate it anew
    void forgetAccelerations() const { (shared_acc_ ? *shared_acc_ : own_acc_).t = std::nan(""); }
    const ModalBladeData& d_;
    AeroDefinition aero_;
    SimSettings set_;
    std::vector<double> eta_ref_;
    std::vector<double> alpha_ref_;
    std::vector<double> vi_;            // frozen induced axial velocity per strip (Inflow::Momentum)
    mutable ZIndex zstart_;
    mutable CacheEntryIndex cache_;
};


// The propeller on a carrier body: carrier --Pin about x_P (frame X_CH on the carrier: hub centre, Pin z
// axis along x_P), Motion -Omega t (minus_x sense)--> hub --Weld--> blade k (k in `blades`, azimuth 2 pi k/N),
// rigid blade mass properties, one BladeForce each (modal or rigid), or chain blades. The hub body carries
// blades.size()/N of the hub's mass properties (and of the extra polar inertia), so that propellers made of
// disjoint blade groups add up to the whole propeller.
struct PropellerAssembly {
    MobilizedBody::Pin hub;
    std::vector<MobilizedBody::Weld> blade;
    std::vector<BladeForce*> force;                 // owned by Simbody
    std::vector<std::unique_ptr<ChainBlade>> chain;  // chain blades (then no `blade`, no `force`)
    std::vector<int> index;                          // blade numbers k

    // carrier/motion: the prescribed carrier (nullptr: a free carrier, rigid or chain blades only)
    PropellerAssembly(SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces, MobilizedBody& carrier,
                      const Transform& X_CH, const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set,
                      const std::vector<int>& blades, const std::vector<double>& eta_ref, const ChainBladeData* chain_data,
                      const CarrierMotion* motion);
    // after realizeTopology: chain joint angles (eta_ref; empty = undeformed) and zero joint speeds
    void initState(State& s, const std::vector<double>& eta_ref) const;
    // loads by the propeller on the carrier, about the hub centre, in the carrier frame C (needs Acceleration)
    std::array<double, 6> hubLoads(const SimbodyMatterSubsystem& matter, const MobilizedBody& carrier, const State& s) const;
    // tip deflection of the assembly's first blade (flap, lag, torsion), elastic part
    std::array<double, 3> tip(const State& s, const ModalBladeData& d) const;
};

}  // namespace whirl::sim

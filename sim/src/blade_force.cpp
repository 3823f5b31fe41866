// The blade force element (blade_force.hpp): strip aerodynamics and the modal equations of one blade.
// SimTK translation unit: no Eigen here.
#include "blade_force.hpp"

#include <cmath>

#include "to_simtk.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

BladeForce::BladeForce(GeneralForceSubsystem& forces, const MobilizedBody& root, const CarrierMotion* motion,
                       const ModalBladeData& data, const AeroDefinition& aero, const SimSettings& set, std::vector<double> eta_ref,
                       std::vector<double> alpha_ref, std::vector<double> vi)
    : forces_(forces), root_(root), motion_(motion), d_(data), aero_(aero), set_(set), eta_ref_(std::move(eta_ref)),
      alpha_ref_(std::move(alpha_ref)), vi_(std::move(vi)) {
    if (d_.n_modes > 0 && !motion_)
        throw Error("modal blades need a prescribed carrier motion (use rigid or chain blades on a free carrier)");
    if (!vi_.empty() && vi_.size() != d_.strips.size())
        throw Error("momentum inflow: one induced velocity per aerodynamic strip is needed");
}

void BladeForce::realizeTopology(State& s) const {
    const int n = d_.n_modes, nl = nLag();
    if (n + nl > 0) zstart_ = forces_.allocateZ(s, Vector(2 * n + nl, 0.0));
    cache_ = forces_.allocateLazyCacheEntry(s, Stage::Velocity, new Value<Workspace>(Workspace{Vector(n + nl, 0.0), {}, {}, {}}));
}

void BladeForce::getLag(const State& s, std::vector<double>& lag) const {
    const int nl = nLag(), n = d_.n_modes;
    lag.assign(nl, 0.0);
    if (nl == 0) return;
    const Vector& z = forces_.getZ(s);
    for (int i = 0; i < nl; ++i) lag[i] = (alpha_ref_.empty() ? 0.0 : alpha_ref_[i / 2]) + set_.alpha_unit * z[zstart_ + 2 * n + i];
}

void BladeForce::getEta(const State& s, std::vector<double>& eta, std::vector<double>& etad) const {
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

BladeForce::Response BladeForce::calcResponse(const State& s, const std::vector<double>& eta, const std::vector<double>& etad,
                                              const std::vector<double>& vi, bool want_strips, const std::vector<double>* lag) const {
    const int n = d_.n_modes;
    if (set_.inflow == Inflow::Momentum && vi.size() != d_.strips.size())
        throw Error("momentum inflow: the blade's induced velocities have not been given (one per strip; "
                    "PropellerSimulation::solveSteady computes them)");
    Response ev;
    const Transform& X_GB = root_.getBodyTransform(s);
    const SpatialVec& V_GB = root_.getBodyVelocity(s);
    const Rotation& R_GB = X_GB.R();
    const SimTK::Vec3 w = ~R_GB * V_GB[0];      // angular velocity, B
    const SimTK::Vec3 v0 = ~R_GB * V_GB[1];     // velocity of the B origin, B
    const SimTK::Vec3 vair = ~R_GB * SimTK::Vec3(-set_.v, 0, 0);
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
        if (!vi.empty()) wrel[2] += vi[si];  // frozen induced inflow along e3 = -x of the hub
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
            ev.strips.push_back({st.geom.r, sf.alpha, sf.cl, sf.cd, sf.at_cl_max, vi.empty() ? 0.0 : vi[si], -F[2]});
    }
    if (n == 0) return ev;
    // root-frame accelerations from the prescribed motion (all mobilities are prescribed)
    const Vector_<SpatialVec>& A_GB = motion_->getBodyAccelerations(s);
    const SimTK::Vec3 al = ~R_GB * A_GB[root_.getMobilizedBodyIndex()][0];
    const SimTK::Vec3 a0 = ~R_GB * A_GB[root_.getMobilizedBodyIndex()][1];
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

void BladeForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector&) const {
    Workspace& w = Value<Workspace>::updDowncast(forces_.updCacheEntry(s, cache_)).upd();
    getEta(s, w.eta, w.etad);
    getLag(s, w.lag);
    const Response ev = calcResponse(s, w.eta, w.etad, vi_, false, nLag() > 0 ? &w.lag : nullptr);
    const Rotation& R_GB = root_.getBodyTransform(s).R();
    bodyForces[root_.getMobilizedBodyIndex()] += SpatialVec(R_GB * ev.M, R_GB * ev.F);
    if (hasStates()) {
        Vector& c = w.zdot;
        for (int k = 0; k < d_.n_modes; ++k) c[k] = ev.etadd[k];
        for (int i = 0; i < nLag(); ++i) c[d_.n_modes + i] = ev.lagdot[i];
        forces_.markCacheValueRealized(s, cache_);
    }
}

void BladeForce::realizeAcceleration(const State& s) const {
    const int n = d_.n_modes, nl = nLag();
    if (n + nl == 0) return;
    const Vector& c = Value<Workspace>::downcast(forces_.getCacheEntry(s, cache_)).get().zdot;
    const Vector& z = forces_.getZ(s);
    Vector& zd = forces_.updZDot(s);
    for (int k = 0; k < n; ++k) {
        zd[zstart_ + k] = z[zstart_ + n + k];
        zd[zstart_ + n + k] = c[k] / set_.eta_unit;
    }
    for (int i = 0; i < nl; ++i) zd[zstart_ + 2 * n + i] = c[n + i] / set_.alpha_unit;
}

}  // namespace whirl::sim

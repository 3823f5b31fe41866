// The chain blade in Simbody (SimTK translation unit: no Eigen here, SPEC §9).
//   parent (hub) --Gimbal at r_root (frame J_0)--> segment 0 --Gimbal at r_1--> segment 1 ... segment N-1
// Springs: Force::MobilityLinearSpring on each Gimbal angle with the diagonal of the joint stiffness; the
// rest (off-diagonal joint stiffness of coupled sections, modal damping, strip aerodynamics) in ChainForce.
#include "chain_blade_sim.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "to_simtk.hpp"
#include "whirl/error.hpp"
#include "whirl/sim/aero.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

SimTK::Rotation bladeFrameInHub(int k, int n_blades) {
    const double psi = 2 * Pi * k / n_blades;
    const SimTK::Vec3 e1(0, std::cos(psi), std::sin(psi)), e3(-1, 0, 0);
    const SimTK::Vec3 e2 = cross(e3, e1);
    Mat33 Rm;
    Rm.col(0) = e1;
    Rm.col(1) = e2;
    Rm.col(2) = e3;
    return Rotation(Rm, true);
}

class ChainForce : public Force::Custom::Implementation {
public:
    ChainForce(const GeneralForceSubsystem& forces, const std::vector<MobilizedBody::Gimbal>& joints, const MobilizedBody& parent,
               const Transform& X_PB, const ChainBladeData& d, const AeroDefinition& aero, double v, double rho)
        : forces_(forces), joints_(joints), parent_(parent), X_PB_(X_PB), d_(d), aero_(aero), v_(v), rho_(rho) {}

    // the force (N) on the tip along its undeformed s3 (in B): a discrete variable of the State (0 unless set);
    // setting it invalidates Stage::Dynamics
    void realizeTopology(State& s) const override {
        tip_force_ = forces_.allocateDiscreteVariable(s, Stage::Dynamics, new Value<Real>(0.0));
    }
    Real getTipForce(const State& s) const { return Value<Real>::downcast(forces_.getDiscreteVariable(s, tip_force_)); }
    void setTipForce(State& s, Real f) const { Value<Real>::updDowncast(forces_.updDiscreteVariable(s, tip_force_)) = f; }

    Real calcPotentialEnergy(const State& s) const override {
        Real pe = 0;
        for (std::size_t i = 0; i < joints_.size(); ++i) {
            const SimTK::Vec3 q = joints_[i].getQ(s);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    if (a != b) pe += 0.5 * d_.segments[i].K[a][b] * q[a] * q[b];
        }
        return pe;
    }

    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        const int nj = static_cast<int>(joints_.size());
        // off-diagonal joint stiffness (the diagonal is in the MobilityLinearSprings)
        for (int i = 0; i < nj; ++i) {
            const SimTK::Vec3 q = joints_[i].getQ(s);
            const int u0 = joints_[i].getFirstUIndex(s);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    if (a != b) mobilityForces[u0 + a] -= d_.segments[i].K[a][b] * q[b];
        }
        // modal damping on the joint speeds
        if (!d_.damping.empty()) {
            const int n = 3 * nj;
            std::vector<double> u(n);
            for (int i = 0; i < nj; ++i) {
                const SimTK::Vec3 ui = joints_[i].getU(s);
                for (int a = 0; a < 3; ++a) u[3 * i + a] = ui[a];
            }
            for (int i = 0; i < nj; ++i) {
                const int u0 = joints_[i].getFirstUIndex(s);
                for (int a = 0; a < 3; ++a) {
                    const double* row = &d_.damping[(3 * i + a) * n];
                    double f = 0;
                    for (int j = 0; j < n; ++j) f += row[j] * u[j];
                    mobilityForces[u0 + a] -= f;
                }
            }
        }
        // strip aerodynamics
        if (rho_ > 0)
            for (const auto& st : d_.strips) {
                StripState dummy;
                const auto [F, r_G, idx] = stripForce(s, st, dummy);
                bodyForces[idx] += SpatialVec(r_G % F, F);
            }
        const Real tip_force = getTipForce(s);
        if (tip_force != 0) {
            const MobilizedBody& last = joints_.back();
            const Rotation R_GB = parent_.getBodyRotation(s) * X_PB_.R();
            const SimTK::Vec3 s3_tip = R_GB * (Rotation(-d_.tip_beta, XAxis) * SimTK::Vec3(0, 0, 1));
            const SimTK::Vec3 F = tip_force * s3_tip;
            const SimTK::Vec3 r_G = last.getBodyRotation(s) * toSim(d_.tip_point);
            bodyForces[last.getMobilizedBodyIndex()] += SpatialVec(r_G % F, F);
        }
    }

    // force on the strip's segment (ground frame), the application point from the segment origin (ground)
    struct StripLoad {
        SimTK::Vec3 F, r_G;
        MobilizedBodyIndex idx;
    };
    StripLoad stripForce(const State& s, const ChainBladeData::Strip& st, StripState& out) const {
        const MobilizedBody& body = joints_[st.segment];
        const Rotation& R = body.getBodyRotation(s);
        const SimTK::Vec3 p = toSim(st.p);
        const SimTK::Vec3 vp = body.findStationVelocityInGround(s, p);
        const SimTK::Vec3 w = SimTK::Vec3(-v_, 0, 0) - vp;
        const SimTK::Vec3 s1 = R * toSim(st.s1), s2 = R * toSim(st.s2), s3 = R * toSim(st.s3);
        const StripForce sf = calcStripForce(aero_, rho_, st.geom.chord, st.geom.width, {w[0], w[1], w[2]},
                                             {s1[0], s1[1], s1[2]}, {s2[0], s2[1], s2[2]}, {s3[0], s3[1], s3[2]});
        out = {st.geom.r, sf.alpha, sf.cl, sf.cd, sf.at_cl_max};
        return {toSim(sf.force), R * p, body.getMobilizedBodyIndex()};
    }

private:
    const GeneralForceSubsystem& forces_;
    std::vector<MobilizedBody::Gimbal> joints_;
    MobilizedBody parent_;
    Transform X_PB_;
    const ChainBladeData& d_;
    AeroDefinition aero_;
    double v_, rho_;
    mutable DiscreteVariableIndex tip_force_;  // set in realizeTopology (Simbody's const topology realization)
};

ChainBlade::ChainBlade(SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces, MobilizedBody& parent,
                       const Transform& X_PB, const ChainBladeData& data, const AeroDefinition& aero, double v,
                       double rho)
    : d_(data), parent_(parent), X_PB_(X_PB) {
    (void)matter;
    const int n = d_.n_segments;
    if (n < 1 || static_cast<int>(d_.segments.size()) != n) throw Error("chain blade: no segments");
    if (!d_.damping.empty() && static_cast<int>(d_.damping.size()) != 9 * n * n)
        throw Error("chain blade: damping matrix of the wrong size");
    joints_.reserve(n);  // `prev` points into joints_
    MobilizedBody* prev = &parent;
    for (int i = 0; i < n; ++i) {
        const auto& sg = d_.segments[i];
        const Mat33 I(sg.inertia[0][0], sg.inertia[0][1], sg.inertia[0][2], sg.inertia[1][0], sg.inertia[1][1],
                      sg.inertia[1][2], sg.inertia[2][0], sg.inertia[2][1], sg.inertia[2][2]);
        Body::Rigid body(MassProperties(sg.mass, toSim(sg.com), Inertia(SymMat33(I[0][0], I[1][0], I[1][1], I[2][0], I[2][1], I[2][2]))));
        // joint frame F on the parent: for the root, B at r_root with the section rotation; else the
        // previous segment's frame moved out by its length and turned by the twist increment
        Transform X_PF;
        if (i == 0)
            X_PF = X_PB * Transform(Rotation(-sg.beta, XAxis), SimTK::Vec3(sg.r_in, 0, 0));
        else {
            const auto& pr = d_.segments[i - 1];
            X_PF = Transform(Rotation(-(sg.beta - pr.beta), XAxis), SimTK::Vec3(sg.r_in - pr.r_in, 0, 0));
        }
        joints_.emplace_back(*prev, X_PF, body, Transform());
        for (int a = 0; a < 3; ++a)
            Force::MobilityLinearSpring(forces, joints_.back(), MobilizerQIndex(a), sg.K[a][a], 0.0);
        prev = &joints_.back();
    }
    force_ = new ChainForce(forces, joints_, parent_, X_PB_, d_, aero, v, rho);
    Force::Custom(forces, force_);
}

void ChainBlade::setJointAngles(State& s, const std::vector<double>& q) const {
    if (static_cast<int>(q.size()) != nq()) throw Error("chain blade: wrong number of joint angles");
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        joints_[i].setQ(s, SimTK::Vec3(q[3 * i], q[3 * i + 1], q[3 * i + 2]));
        joints_[i].setU(s, SimTK::Vec3(0));
    }
}

std::vector<double> ChainBlade::jointAngles(const State& s) const {
    std::vector<double> q(nq());
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const SimTK::Vec3 v = joints_[i].getQ(s);
        for (int a = 0; a < 3; ++a) q[3 * i + a] = v[a];
    }
    return q;
}

std::vector<double> ChainBlade::jointAccelerations(const State& s) const {
    std::vector<double> a(nq());
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const SimTK::Vec3 v = joints_[i].getUDot(s);
        for (int k = 0; k < 3; ++k) a[3 * i + k] = v[k];
    }
    return a;
}

std::array<double, 3> ChainBlade::tip(const State& s) const {
    const MobilizedBody& last = joints_.back();
    const Transform X_GB = parent_.getBodyTransform(s) * X_PB_;
    const SimTK::Vec3 p = ~X_GB * last.findStationLocationInGround(s, toSim(d_.tip_point));
    const SimTK::Vec3 dp = p - SimTK::Vec3(d_.tip_radius, 0, 0);
    const Rotation R_BS(-d_.tip_beta, XAxis);
    // rotation of the last segment relative to its undeformed orientation, in B
    const Rotation R_B_last = ~X_GB.R() * last.getBodyRotation(s);
    const Rotation R_B_last0(-d_.segments.back().beta, XAxis);
    const Vec4 aa = (R_B_last * ~R_B_last0).convertRotationToAngleAxis();
    return {dot(R_BS * SimTK::Vec3(0, 0, 1), dp), dot(R_BS * SimTK::Vec3(0, 1, 0), dp), aa[0] * aa[1]};
}

std::vector<StripState> ChainBlade::strips(const State& s) const {
    std::vector<StripState> out;
    const SimTK::Vec3 x_hub = -(parent_.getBodyRotation(s) * X_PB_.R() * SimTK::Vec3(0, 0, 1));  // rotor axis, G
    for (const auto& st : d_.strips) {
        StripState ss;
        ss.axial_force = dot(force_->stripForce(s, st, ss).F, x_hub);
        out.push_back(ss);
    }
    return out;
}

void ChainBlade::setTipForce(State& s, double f) const { force_->setTipForce(s, f); }

NonlinearResult ChainBlade::solveEquilibrium(const MultibodySystem& system, State& s, const std::vector<double>& q0) const {
    auto residual = [&](const std::vector<double>& q, std::vector<double>& r) {
        setJointAngles(s, q);
        system.prescribe(s);
        system.realize(s, Stage::Acceleration);
        r = jointAccelerations(s);
    };
    std::vector<double> r0;
    residual(q0, r0);
    double f0 = 0;
    for (double v : r0) f0 = std::max(f0, std::abs(v));
    const NonlinearResult nr = solveNonlinear(residual, q0, std::max(1e-9, 1e-11 * f0), "steady state of the chain blade");
    std::vector<double> r;
    residual(nr.x, r);  // leave the solution realized in s
    return nr;
}

void ChainBlade::linearise(const MultibodySystem& system, State& s, std::vector<double>& Mout, std::vector<double>& Kout) const {
    const int n = nq();
    const std::vector<double> q0 = jointAngles(s);
    std::vector<int> uidx(n);
    for (std::size_t i = 0; i < joints_.size(); ++i)
        for (int a = 0; a < 3; ++a) uidx[3 * i + a] = joints_[i].getFirstUIndex(s) + a;
    setJointAngles(s, q0);
    system.prescribe(s);
    system.realize(s, Stage::Position);
    Matrix Mfull;
    system.getMatterSubsystem().calcM(s, Mfull);
    Mout.assign(n * n, 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Mout[i * n + j] = Mfull(uidx[i], uidx[j]);
    // J = d(udot)/dq by central differences, K = -M J
    std::vector<double> J(n * n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        std::vector<double> q = q0, ap, am;
        q[j] = q0[j] + h;
        setJointAngles(s, q);
        system.prescribe(s);
        system.realize(s, Stage::Acceleration);
        ap = jointAccelerations(s);
        q[j] = q0[j] - h;
        setJointAngles(s, q);
        system.prescribe(s);
        system.realize(s, Stage::Acceleration);
        am = jointAccelerations(s);
        for (int i = 0; i < n; ++i) J[i * n + j] = (ap[i] - am[i]) / (2 * h);
    }
    Kout.assign(n * n, 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double k = 0;
            for (int l = 0; l < n; ++l) k -= Mout[i * n + l] * J[l * n + j];
            Kout[i * n + j] = k;
        }
    setJointAngles(s, q0);
}

std::vector<double> ChainBlade::stateMatrix(const MultibodySystem& system, State& s) const {
    const int n = nq(), n2 = 2 * n;
    const std::vector<double> q0 = jointAngles(s);
    // q' and u' of the joints at angles q and speeds u (u: one component j set to du, the others zero)
    auto derivatives = [&](const std::vector<double>& q, int j, double du, std::vector<double>& qd, std::vector<double>& ud) {
        setJointAngles(s, q);
        if (j >= 0) joints_[j / 3].setOneU(s, MobilizerUIndex(j % 3), du);
        system.prescribe(s);
        system.realize(s, Stage::Acceleration);
        qd.resize(n);
        for (std::size_t i = 0; i < joints_.size(); ++i)
            for (int a = 0; a < 3; ++a) qd[3 * i + a] = joints_[i].getOneQDot(s, MobilizerQIndex(a));
        ud = jointAccelerations(s);
    };
    std::vector<double> A(static_cast<std::size_t>(n2) * n2, 0.0);
    const double h = 1e-6;
    std::vector<double> qp, up, qm, um;
    for (int j = 0; j < n2; ++j) {
        if (j < n) {  // d/dq at zero speeds: q' = N(q) u stays 0
            std::vector<double> q = q0;
            q[j] = q0[j] + h;
            derivatives(q, -1, 0, qp, up);
            q[j] = q0[j] - h;
            derivatives(q, -1, 0, qm, um);
        } else {
            derivatives(q0, j - n, h, qp, up);
            derivatives(q0, j - n, -h, qm, um);
        }
        for (int i = 0; i < n; ++i) {
            A[static_cast<std::size_t>(i) * n2 + j] = (qp[i] - qm[i]) / (2 * h);
            A[static_cast<std::size_t>(n + i) * n2 + j] = (up[i] - um[i]) / (2 * h);
        }
    }
    std::vector<double> qd, ud;
    derivatives(q0, -1, 0, qd, ud);  // leave the reference realized in s
    return A;
}

void prepareChainDamping(ChainBladeData& d, const AeroDefinition& aero, double omega, double zeta) {
    d.damping.clear();
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Body::Rigid massless(MassProperties(0, SimTK::Vec3(0), Inertia(0)));
    const Transform X_spin(Rotation(Pi / 2, YAxis));  // Pin z axis along x_P
    MobilizedBody::Pin hub(matter.Ground(), X_spin, massless, X_spin);
    Motion::Steady(hub, -omega);  // default sense: rotation vector along -x_P
    ChainBlade chain(matter, forces, hub, Transform(bladeFrameInHub(0, 1)), d, aero, 0.0, 0.0);
    State s = system.realizeTopology();
    s.setTime(0);
    chain.setJointAngles(s, std::vector<double>(chain.nq(), 0.0));
    std::vector<double> M, K;
    chain.linearise(system, s, M, K);
    std::vector<double> C = modalDampingMatrix(M, K, chain.nq(), zeta, d.omega_n);
    d.damping = std::move(C);
}

ChainBladeData prepareChainBlade(const PropellerDefinition& prop, const SimSettings& set) {
    if (set.unsteady_lift) throw Error("unsteady lift (Jones-Wagner) is not implemented for chain blades; use modal or rigid");
    ChainBladeData d = buildChainBlade(prop.blade, prop.aero, prop.collectiveFor(set.pitch_075), set.n_segments);
    prepareChainDamping(d, prop.aero, prop.omega, prop.blade.damping_ratio);
    return d;
}

TipHistory chainFreeVibration(const PropellerDefinition& prop, const SimSettings& set, double tip_force, double t_end,
                              double dt_out) {
    if (!(dt_out > 0) || !(t_end >= 0)) throw Error("chainFreeVibration: need dt_out > 0 and t_end >= 0");
    const ChainBladeData d = prepareChainBlade(prop, set);
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Body::Rigid massless(MassProperties(0, SimTK::Vec3(0), Inertia(0)));
    const Transform X_spin(Rotation(Pi / 2, YAxis));
    MobilizedBody::Pin hub(matter.Ground(), X_spin, massless, X_spin);
    Motion::Steady(hub, -prop.omega);
    ChainBlade chain(matter, forces, hub, Transform(bladeFrameInHub(0, 1)), d, prop.aero, set.v, set.rho);
    State s = system.realizeTopology();
    s.setTime(0);
    TipHistory out;
    const NonlinearResult ss = chain.solveEquilibrium(system, s, std::vector<double>(chain.nq(), 0.0));
    out.steady = chain.tip(s);
    chain.setTipForce(s, tip_force);
    const NonlinearResult pl = chain.solveEquilibrium(system, s, ss.x);
    chain.setTipForce(s, 0.0);
    chain.setJointAngles(s, pl.x);
    RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(set.accuracy);
    integ.setMaximumStepSize(dt_out);
    integ.initialize(s);
    const int ns = static_cast<int>(std::floor(t_end / dt_out + 1e-9)) + 1;
    for (int i = 0; i < ns; ++i) {
        const double t = i * dt_out;
        while (integ.getTime() < t - 1e-14 * std::max(1.0, t)) integ.stepTo(t);
        State st = integ.getState();
        system.realize(st, Stage::Position);
        out.t.push_back(t);
        out.tip.push_back(chain.tip(st));
    }
    out.steps = integ.getNumStepsTaken();
    return out;
}

}  // namespace whirl::sim

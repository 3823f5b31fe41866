// The Simbody propeller: rigid-body hub loads against analytic rigid-body dynamics, steady thrust and
// torque against an independent blade-element quadrature, and the modal blade against the FE.
// References: Euler's equations for an axisymmetric rotor on a moving base (e.g. Goldstein, Classical
// Mechanics, §5.6; the gyroscopic moment I_p Omega x omega of thesis Eq. 2.17); strip theory of thesis
// §3.1.1 (lift slope 2 pi, |C_L| <= 1.5, C_D = 0.15, no induced velocity).
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>
#include <thread>

#include <Eigen/Dense>

#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/modal_blade.hpp"
#include "whirl/sim/propeller_sim.hpp"

using namespace whirl;
using namespace whirl::sim;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }

Eigen::Matrix3d rot(int axis, double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::Unit(axis)).toRotationMatrix(); }

// angular velocity of the carrier in its own frame for body-fixed x-y-z angles q (rates qd)
Eigen::Vector3d omegaBody(const double q[3], const double qd[3]) {
    const Eigen::Matrix3d R2 = rot(1, q[1]), R3 = rot(2, q[2]);
    return (R2 * R3).transpose() * Eigen::Vector3d(qd[0], 0, 0) + R3.transpose() * Eigen::Vector3d(0, qd[1], 0) +
           Eigen::Vector3d(0, 0, qd[2]);
}

}  // namespace

TEST(PropellerSim, RigidRotorInVacuumMatchesRigidBodyDynamics) {
    // Loads by the rotor on the carrier: F = -m a, M = -(I w_dot + w x I (w + s Omega x)) in the carrier
    // frame (axisymmetric rotor: I constant in the carrier frame, centre of mass at the hub centre).
    for (RotationSense sense : {RotationSense::MinusX, RotationSense::PlusX}) {
        PropellerDefinition p = reference();
        p.rotation = sense;
        SimSettings set;
        set.blades = BladeModel::Rigid;
        set.rho = 0.0;
        set.pitch_075 = 30 * kDegToRad;
        const std::array<double, 6> amp = {0.01, -0.02, 0.015, 0.003, 0.02, -0.025};
        const std::array<double, 6> f = {3.0, 5.0, 7.0, 2.0, 9.0, 11.0};
        const std::array<double, 6> ph = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
        const HubMotion hm = HubMotion::harmonic(amp, f, ph);
        PropellerSimulation sim(p, set);
        const auto samples = sim.simulate(hm, 0.3, 0.01);
        const whirl::test::RigidProps rp = whirl::test::rigidProps(p, set.pitch_075);
        // the rotor is axisymmetric about x: mirrored or not, the same tensor
        const double s = rotationSign(sense);
        double max_err = 0, scale = 0;
        for (const auto& smp : samples) {
            double q[6], qd[6], qdd[6];
            hm.eval(smp.t, q, qd, qdd);
            const Eigen::Matrix3d R_GC = rot(0, q[3]) * rot(1, q[4]) * rot(2, q[5]);
            const Eigen::Vector3d F = -rp.m * R_GC.transpose() * Eigen::Vector3d(qdd[0], qdd[1], qdd[2]);
            const Eigen::Vector3d w = omegaBody(q + 3, qd + 3);
            const double h = 1e-6;
            double qp[6], qdp[6], qddp[6], qm[6], qdm[6], qddm[6];
            hm.eval(smp.t + h, qp, qdp, qddp);
            hm.eval(smp.t - h, qm, qdm, qddm);
            const Eigen::Vector3d wdot = (omegaBody(qp + 3, qdp + 3) - omegaBody(qm + 3, qdm + 3)) / (2 * h);
            const Eigen::Vector3d spin(s * p.omega, 0, 0);
            const Eigen::Vector3d M = -(rp.I * wdot + w.cross(rp.I * (w + spin)));
            for (int i = 0; i < 3; ++i) {
                max_err = std::max({max_err, std::abs(smp.load[i] - F[i]), std::abs(smp.load[3 + i] - M[i])});
                scale = std::max({scale, std::abs(F[i]), std::abs(M[i])});
            }
        }
        EXPECT_LT(max_err / scale, 1e-6) << "sense " << toString(sense) << " scale " << scale;
        EXPECT_GT(scale, 1.0);  // the test motion produces substantial loads (gyroscopic ~ I_p Omega w)
    }
}

namespace {
// Independent blade-element quadrature (thesis strip model) of thrust and torque of the rigid propeller.
void bladeElement(const PropellerDefinition& p, double V, double pitch075, double rho, double& T, double& Q) {
    const auto& st = p.blade.stations;
    auto lin = [&](double r, auto get) { return whirl::test::stationLinear(p, r, get); };
    const double R = st.back().r, r0 = st.front().r, dr = (R - r0) / p.aero.n_strips;
    const double coll = pitch075 - lin(0.75 * R, [](const Station& s) { return s.twist; });
    T = Q = 0;
    for (int i = 0; i < p.aero.n_strips; ++i) {
        const double r = r0 + (i + 0.5) * dr;
        const double c = lin(r, [](const Station& s) { return s.chord; });
        const double beta = coll + lin(r, [](const Station& s) { return s.twist; });
        const double ut = p.omega * r, phi = std::atan2(V, ut), W2 = V * V + ut * ut;
        const double cl = std::clamp(p.aero.cl_alpha * (beta - phi), -p.aero.cl_max, p.aero.cl_max);
        const double L = 0.5 * rho * W2 * c * dr * cl, D = 0.5 * rho * W2 * c * dr * p.aero.cd_min;
        T += p.n_blades * (L * std::cos(phi) - D * std::sin(phi));
        Q += p.n_blades * r * (L * std::sin(phi) + D * std::cos(phi));
    }
}
}  // namespace

TEST(PropellerSim, SteadyThrustAndTorqueMatchBladeElementQuadrature) {
    const PropellerDefinition& p = reference();
    int n_clipped = 0;
    for (double V : {28.4, 80.0, 142.0, 198.8})
        for (double pitch : {15.0, 35.0, 50.0}) {
            SimSettings set;
            set.blades = BladeModel::Rigid;
            set.v = V;
            set.pitch_075 = pitch * kDegToRad;
            PropellerSimulation sim(p, set);
            const SteadyState ss = sim.solveSteady();
            double T, Q;
            bladeElement(p, V, set.pitch_075, set.rho, T, Q);
            const double scale = std::max(std::abs(T), 100.0), qscale = std::max(std::abs(Q), 100.0);
            EXPECT_NEAR(ss.thrust, T, 1e-6 * scale) << "V " << V << " pitch " << pitch;
            EXPECT_NEAR(ss.torque, Q, 1e-6 * qscale) << "V " << V << " pitch " << pitch;
            // axial flow, symmetric rotor: no in-plane hub loads
            for (int i : {1, 2, 4, 5}) EXPECT_NEAR(ss.load[i], 0.0, 1e-9 * (scale + qscale)) << i;
            if (ss.stalled) ++n_clipped;
        }
    EXPECT_GT(n_clipped, 0) << "the C_L limit must be exercised by some case";
}

TEST(PropellerSim, ModalBladeSteadyStateIsStaticFESolution) {
    // In vacuum the modal blade's steady deflection is the FE static solution under the centrifugal load
    // projected on the modes: K_r eta = -Phi^T int N^T rho W^T [Omega]x^2 p0 (a consistency check of the
    // Simbody element's inertial forcing against the FE's own matrices), and the torque is zero.
    const PropellerDefinition& p = reference();
    const SimSettings set = whirl::test::modalInVacuum();
    PropellerSimulation sim(p, set);
    const SteadyState ss = sim.solveSteady();
    const ModalBladeData d = buildModalBlade(p.blade, p.aero, p.collectiveFor(set.pitch_075), p.omega, 3);
    for (int k = 0; k < 3; ++k) {
        // generalised centrifugal force: -tr([w]x^2^T Q_k) with w = Omega e3
        const double W2 = p.omega * p.omega;
        const double f = W2 * (d.Q[k][0][0] + d.Q[k][1][1]);  // [e3]x^2 = diag(-1, -1, 0)
        EXPECT_NEAR(ss.eta[k], f / d.K[k * 3 + k], 1e-9 * std::abs(f / d.K[k * 3 + k]) + 1e-14) << "mode " << k;
    }
    EXPECT_NEAR(ss.torque, 0.0, 1e-9);
    EXPECT_LT(ss.iterations, 10);
}

// The steady state is solved once per simulation object and is a value the runs start from, never a member that a
// later solveSteady() rewrites under a concurrent simulate() (a data race before: solveSteady() re-solved into the
// members that simulate() read outside the lock). Here solveSteady() is called on a const object while two pulse runs
// of the same object are in flight: every steady state equals the first one, and both runs equal a run of a fresh
// object bit for bit (Simbody's integration is deterministic; the runs share nothing mutable).
TEST(PropellerSim, SteadyStateIsOneValueSharedByConcurrentRuns) {
    SimSettings set;
    set.blades = BladeModel::Modal;
    set.n_modes = 3;
    set.v = 100.0;
    set.pitch_075 = 35 * kDegToRad;
    set.threads = 1;
    const HubMotion pulse = HubMotion::raisedCosine(4, 5e-4, 1.0 / 30);
    const PropellerSimulation fresh(reference(), set);
    const std::vector<HubLoadSample> ref = fresh.simulate(pulse, 0.05, 1e-3);
    const PropellerSimulation shared(reference(), set);
    std::vector<HubLoadSample> a, b;
    std::thread ta([&] { a = shared.simulate(pulse, 0.05, 1e-3); });
    std::thread tb([&] { b = shared.simulate(pulse, 0.05, 1e-3); });
    std::vector<SteadyState> steady;
    for (int i = 0; i < 20; ++i) steady.push_back(shared.solveSteady());
    ta.join();
    tb.join();
    for (const SteadyState& s : steady) {
        EXPECT_EQ(s.eta, steady.front().eta);
        EXPECT_EQ(s.load, steady.front().load);
    }
    EXPECT_EQ(steady.front().eta, fresh.solveSteady().eta);
    ASSERT_EQ(a.size(), ref.size());
    ASSERT_EQ(b.size(), ref.size());
    for (std::size_t k = 0; k < ref.size(); ++k) {
        EXPECT_EQ(a[k].load, ref[k].load) << k;
        EXPECT_EQ(b[k].load, ref[k].load) << k;
    }
}

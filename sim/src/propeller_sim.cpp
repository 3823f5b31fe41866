// Simbody propeller model (SimTK translation unit: no Eigen here, SPEC §9).
//
//   Ground --Bushing (6 DOF, Motion::Custom at position level: the hub motion)--> carrier
//   carrier --Pin about x_P (Motion::Custom: q = -Omega t)--> hub
//   hub --Weld (blade frame B_k at azimuth 2 pi k / N)--> blade root body k (rigid blade mass properties)
//   Force::Custom per blade: strip aerodynamics and, for modal blades, the modal coordinates as z states.
//   Chain blades instead: hub --Gimbal--> segment 0 --Gimbal--> ... (chain_blade.cpp, chain_blade.hpp).
// With the hub motion prescribed the blades are dynamically independent: each blade is simulated in its
// own System (in parallel threads) and the hub loads are summed.
#include "whirl/sim/propeller_sim.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include <Simbody.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "propeller_assembly.hpp"
#include "whirl/error.hpp"
#include "whirl/roots.hpp"

namespace whirl::sim {

const char* toString(BladeModel b) { return b == BladeModel::Rigid ? "rigid" : b == BladeModel::Modal ? "modal" : "chain"; }
const char* toString(Inflow i) { return i == Inflow::Momentum ? "momentum" : "none"; }
const char* toString(StepPolicy p) { return p == StepPolicy::Free ? "free" : p == StepPolicy::Bdf ? "bdf" : "capped"; }
StepPolicy parseStepPolicy(const std::string& s) {
    if (s == "free") return StepPolicy::Free;
    if (s == "capped") return StepPolicy::Capped;
    if (s == "bdf") return StepPolicy::Bdf;
    throw InputError("command line", 0, "--step", "must be one of free|capped|bdf", s);
}
Inflow parseInflow(const std::string& s) {
    if (s == "none") return Inflow::None;
    if (s == "momentum") return Inflow::Momentum;
    throw InputError("command line", 0, "--inflow", "must be one of none|momentum", s);
}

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

// ---- PropellerAssembly ------------------------------------------------------------------------
PropellerAssembly::PropellerAssembly(SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces, MobilizedBody& carrier,
                                     const Transform& X_CH, const PropellerDefinition& p, const ModalBladeData& d,
                                     const SimSettings& set, const std::vector<int>& blades, const std::vector<double>& eta_ref,
                                     const ChainBladeData* chain_data, const CarrierMotion* motion)
    : index(blades) {
    if (chain_data && set.inflow == Inflow::Momentum)
        throw Error("the momentum-inflow option is implemented for rigid and modal blades, not for chain blades");
    std::shared_ptr<PrescribedAccelerations> acc;  // shared by the blade forces of this System
    const HubDefinition& h = p.hub;
    const double f = static_cast<double>(blades.size()) / p.n_blades;
    // (the m_scale polar-inertia compensation of keep_polar_inertia is not a body here: it may be negative; the
    // identification adds its gyroscopic terms to H, identify.hpp)
    Body::Rigid hubBody(MassProperties(f * h.mass, SimTK::Vec3(0),
                                       Inertia(f * (h.polar_inertia + p.extra_polar_inertia), f * h.transverse_inertia,
                                               f * h.transverse_inertia)));
    const Transform X_spin(Rotation(Pi / 2, YAxis));  // Pin z axis along x_P
    hub = MobilizedBody::Pin(carrier, X_CH * X_spin, hubBody, X_spin);
    // minus_x: the hub turns about -x_P; blade k starts at azimuth 2 pi k / N
    Motion::Custom(hub, new SpinMotion(-p.omega, 0.0));
    for (int k : blades) {
        if (chain_data) {
            chain.push_back(std::make_unique<ChainBlade>(matter, forces, hub, Transform(bladeFrameInHub(k, p.n_blades)),
                                                         *chain_data, p.aero, set.v, set.rho));
            continue;
        }
        Inertia I(SymMat33(d.inertia[0][0], d.inertia[1][0], d.inertia[1][1], d.inertia[2][0], d.inertia[2][1],
                           d.inertia[2][2]));
        const SimTK::Vec3 com = toSim(d.first_moment) / d.mass;
        Body::Rigid bladeBody(MassProperties(d.mass, com, I));
        blade.push_back(MobilizedBody::Weld(hub, Transform(bladeFrameInHub(k, p.n_blades)), bladeBody, Transform()));
        force.push_back(new BladeForce(forces, matter, blade.back(), motion ? &carrier : nullptr, motion, d, p.aero, set, eta_ref));
        if (!acc) acc = std::make_shared<PrescribedAccelerations>();
        force.back()->shareAccelerations(acc);
        Force::Custom(forces, force.back());
    }
}

void PropellerAssembly::initState(State& s, const std::vector<double>& eta_ref) const {
    if (!eta_ref.empty())
        for (const auto& c : chain) c->setJointAngles(s, eta_ref);
}

std::array<double, 6> PropellerAssembly::hubLoads(const SimbodyMatterSubsystem& matter, const MobilizedBody& carrier,
                                                  const State& s) const {
    Vector_<SpatialVec> r;
    matter.calcMobilizerReactionForces(s, r);
    const SpatialVec& f = r[hub.getMobilizedBodyIndex()];  // on the hub from the carrier, at the hub origin, G
    const Rotation& R_GC = carrier.getBodyTransform(s).R();
    const SimTK::Vec3 F = -(~R_GC * f[1]), M = -(~R_GC * f[0]);
    return {F[0], F[1], F[2], M[0], M[1], M[2]};
}

std::array<double, 3> PropellerAssembly::tip(const State& s, const ModalBladeData& d) const {
    std::array<double, 3> t{};
    if (!chain.empty()) return chain.front()->tip(s);
    if (force.empty() || d.n_modes == 0) return t;
    std::vector<double> eta, etad;
    force.front()->getEta(s, eta, etad);
    for (int j = 0; j < d.n_modes; ++j) {
        t[0] += d.tip_flap[j] * eta[j];
        t[1] += d.tip_lag[j] * eta[j];
        t[2] += d.tip_torsion[j] * eta[j];
    }
    return t;
}

namespace {
// The blades `blades` of the propeller on a prescribed carrier, in one System (the blades are dynamically
// independent under prescribed hub motion, so disjoint blade groups may run in separate threads).
struct PropellerSystem {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Bushing carrier;
    CarrierMotion* motion = nullptr;  // owned by Simbody
    std::unique_ptr<PropellerAssembly> prop;
    State state;

    // chain: eta_ref is the chain's initial joint angles (empty: undeformed)
    PropellerSystem(const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set, const std::vector<int>& blades,
                    const HubMotion& hm, const std::vector<double>& eta_ref, const ChainBladeData* chain_data = nullptr) {
        const bool mirror = p.rotation == RotationSense::PlusX;
        Body::Rigid massless(MassProperties(0, SimTK::Vec3(0), Inertia(0)));
        carrier = MobilizedBody::Bushing(matter.Ground(), Transform(), massless, Transform());
        motion = new CarrierMotion(hm, mirror);
        Motion::Custom(carrier, motion);
        prop = std::make_unique<PropellerAssembly>(matter, forces, carrier, Transform(), p, d, set, blades, eta_ref, chain_data, motion);
        state = system.realizeTopology();
        if (chain_data) prop->initState(state, eta_ref);
    }
    void setAlphaRef(const std::vector<double>& a) {
        for (auto* f : prop->force) f->setAlphaRef(a);
    }
    // integrate the smooth piece k of the hub motion next (HubMotion::breaks)
    void setPiece(int k) {
        motion->setPiece(k);
        for (auto* f : prop->force) f->forgetAccelerations();
    }
    void setInducedVelocity(const std::vector<double>& vi) {
        for (auto* f : prop->force) f->setInducedVelocity(vi);
    }
    std::array<double, 6> hubLoads(const State& s) const { return prop->hubLoads(matter, carrier, s); }
};

// Roots of n independent scalar equations g_i(x_i) = 0 (g(x, r) fills every r_i, and r_i depends on x_i
// only), each g_i continuous with g_i -> -inf / +inf as x_i -> -inf / +inf (true of the momentum residual,
// whose momentum term grows as x^2 faster than the strip force). Per equation Whirl's one bracketed root
// finder (whirl/roots.hpp: a bracket search from x0_i in the direction the residual's sign asks for, then
// TOMS 748) to xtol_i; a root that does not converge is an error naming the strip.
std::vector<double> solveIndependentRoots(const std::function<void(const std::vector<double>&, std::vector<double>&)>& g,
                                          const std::vector<double>& x0, const std::vector<double>& step,
                                          const std::vector<double>& xtol, const std::string& what) {
    const std::size_t n = x0.size();
    std::vector<double> x = x0, r(n);
    g(x, r);
    const std::vector<double> r0 = r;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(r0[i])) throw Error(fmt::format("{}: non-finite residual at strip {} (x = {:g})", what, i + 1, x0[i]));
        if (r0[i] == 0.0) continue;
        std::vector<double> xi = x;  // the other strips do not enter r_i
        auto fi = [&](double v) {
            xi[i] = v;
            g(xi, r);
            if (!std::isfinite(r[i])) throw Error(fmt::format("{}: non-finite residual at strip {} (x = {:g})", what, i + 1, v));
            return r[i];
        };
        RootOptions ro;
        ro.x_tol_rel = 0.0;
        ro.x_tol_abs = xtol[i];
        ro.max_iterations = 200;
        const double dir = r0[i] < 0 ? 1.0 : -1.0;
        const RootResult rr = findRootFrom(fi, x0[i], dir * step[i], -1e12, 1e12, ro);
        if (!rr.converged)
            throw Error(fmt::format("{}: the root search did not converge for strip {} ({})", what, i + 1, rr.message));
        x[i] = rr.x;
    }
    return x;
}

}  // namespace

// ------------------------------------------------------------------------------------------------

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
    Steady calcSteady() const;
    // plus_x is simulated as the mirror image: loads back to the real propeller
    void mirrorLoads(std::array<double, 6>& l) const {
        if (prop.rotation == RotationSense::PlusX)
            for (int j = 0; j < 6; ++j) l[j] *= kMirror[j];
    }
};

const PropellerSimulation::Steady& PropellerSimulation::steady() const {
    std::lock_guard<std::mutex> lock(impl_->steady_mutex);
    if (!impl_->steady) impl_->steady = std::make_shared<const Steady>(impl_->calcSteady());
    return *impl_->steady;
}

PropellerSimulation::PropellerSimulation(const PropellerDefinition& prop, const SimSettings& settings)
    : impl_(std::make_unique<Impl>()) {
    if (!(settings.rho >= 0)) throw Error(fmt::format("air density must be >= 0 (got {:g})", settings.rho));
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

PropellerSimulation::Steady PropellerSimulation::Impl::calcSteady() const {
    const Impl& m = *this;
    const int n = m.data.n_modes;
    Steady st;
    SteadyState& out = st.state;
    // the first guess: the undeformed blade (chain: every joint at zero)
    st.eta.assign(m.chain ? 3 * m.set.n_segments : n, 0.0);
    // the steady state is the same for every blade (axial flow): solve on blade 0 alone
    const ChainBladeData* cd = m.chain.get();
    PropellerSystem bs(m.prop, m.data, m.set, {0}, HubMotion::none(), std::vector<double>(n, 0.0), cd);
    State& s = bs.state;
    const bool momentum = m.set.inflow == Inflow::Momentum;
    st.vi.clear();
    if (momentum) bs.setInducedVelocity(std::vector<double>(m.data.strips.size(), 0.0));
    bs.system.prescribe(s);  // prescribed q, u at the state's time (the integrators do this themselves)
    bs.system.realize(s, Stage::Velocity);
    // modal equilibrium at the blade force's current induced velocities, Newton from eta0
    const std::vector<double> zero(n, 0.0);
    double ftol = 0;
    auto solveEta = [&](const std::vector<double>& eta0) {
        const BladeForce& f = *bs.prop->force.front();
        auto residual = [&](const std::vector<double>& eta, std::vector<double>& r) { r = f.evaluate(s, eta, zero, false).etadd; };
        if (ftol == 0) {  // scale: accelerations ~ omega_1^2 * eta; tolerance relative to the centrifugal forcing
            std::vector<double> r0;
            residual(std::vector<double>(n, 0.0), r0);
            double f0 = 0;
            for (double v : r0) f0 = std::max(f0, std::abs(v));
            ftol = std::max(1e-12, 1e-11 * f0);
        }
        const NonlinearResult nr = solveNonlinear(residual, eta0, ftol, "steady state of the modal blade");
        st.eta = nr.x;
        out.iterations += nr.iterations;
        out.residual = nr.residual;
    };
    if (cd) {  // chain: Newton on the joint angles, residual = joint accelerations at zero joint speeds
        const NonlinearResult nr = bs.prop->chain.front()->solveEquilibrium(bs.system, s, st.eta);
        st.eta = nr.x;
        out.iterations = nr.iterations;
        out.residual = nr.residual;
        // the isolated chain blade's state matrix at its equilibrium (see SteadyState)
        out.blade_state_matrix = bs.prop->chain.front()->stateMatrix(bs.system, s);
    } else if (!momentum) {
        if (n > 0) solveEta(std::vector<double>(n, 0.0));
    } else {
        // Annulus momentum inflow (see Inflow): per strip N * axial force(v_i) = dT_momentum(v_i), alternated with
        // the modal equilibrium (a fixed point: the inflow changes the loads, the deflection changes the strips)
        BladeForce& f = *bs.prop->force.front();
        const auto& strips = m.data.strips;
        const std::size_t ns = strips.size();
        const double V = m.set.v, rho = m.set.rho, Nb = m.prop.n_blades;
        std::vector<double> step(ns), xtol(ns);
        double wmax = 0;
        for (std::size_t i = 0; i < ns; ++i) {
            const double W = std::hypot(V, m.prop.omega * strips[i].geom.r);
            wmax = std::max(wmax, W);
            step[i] = std::max(0.02 * W, 0.1);
            xtol[i] = 1e-12 * std::max(W, 1.0);
        }
        std::vector<double> vi(ns, 0.0);
        const int max_outer = 100;
        bool converged = false;
        double dv = 0;
        for (int it = 1; it <= max_outer && !converged; ++it) {
            if (n > 0) solveEta(st.eta);
            const std::vector<double>& eta = st.eta;
            auto g = [&](const std::vector<double>& v, std::vector<double>& r) {
                f.setInducedVelocity(v);
                const auto ev = f.evaluate(s, eta, zero, true);
                r.resize(ns);
                for (std::size_t i = 0; i < ns; ++i)
                    r[i] = rho > 0 ? annulusMomentumThrust(rho, V, v[i], strips[i].geom.r, strips[i].geom.width) -
                                         Nb * ev.strips[i].axial_force
                                   : v[i];  // vacuum: no air, no induced velocity
            };
            const std::vector<double> vn = solveIndependentRoots(g, vi, step, xtol, "momentum inflow (annulus BEM)");
            dv = 0;
            for (std::size_t i = 0; i < ns; ++i) dv = std::max(dv, std::abs(vn[i] - vi[i]));
            vi = vn;
            f.setInducedVelocity(vi);
            out.inflow_iterations = it;
            converged = n == 0 || dv <= 1e-10 * std::max(wmax, 1.0);
        }
        if (!converged)
            throw Error(fmt::format("steady state with momentum inflow at V = {:.4g} m/s, pitch {:.3f} deg: the inflow / "
                                    "modal-equilibrium iteration did not converge in {} iterations (last change of v_i "
                                    "{:.3g} m/s)",
                                    V, m.set.pitch_075 * kRadToDeg, max_outer, dv));
        if (n > 0) solveEta(st.eta);  // the equilibrium at the final induced velocities
        st.vi = vi;
        double sw = 0;
        for (std::size_t i = 0; i < ns; ++i) {
            const double w = strips[i].geom.r * strips[i].geom.width;  // annulus area / 2 pi
            out.mean_induced_velocity += w * vi[i];
            sw += w;
        }
        out.mean_induced_velocity /= sw;
        out.mean_axial_induction = V > 0 ? out.mean_induced_velocity / V : 0.0;
    }
    if (!cd && n > 0) {  // the isolated blade's state matrix at the steady state (see SteadyState)
        const BladeForce& f = *bs.prop->force.front();
        const int N2 = 2 * n;
        out.blade_state_matrix.assign(static_cast<std::size_t>(N2) * N2, 0.0);
        for (int k = 0; k < n; ++k) {
            out.blade_state_matrix[static_cast<std::size_t>(k) * N2 + n + k] = 1.0;  // d eta / dt = eta'
        }
        for (int j = 0; j < N2; ++j) {
            const double h = 1e-6;
            std::vector<double> ep = st.eta, em = st.eta, dp = zero, dm = zero;
            if (j < n) {
                ep[j] += h;
                em[j] -= h;
            } else {
                dp[j - n] += h;
                dm[j - n] -= h;
            }
            const std::vector<double> ap = f.evaluate(s, ep, dp, false).etadd, am = f.evaluate(s, em, dm, false).etadd;
            for (int k = 0; k < n; ++k) out.blade_state_matrix[static_cast<std::size_t>(n + k) * N2 + j] = (ap[k] - am[k]) / (2 * h);
        }
    }
    st.alpha.clear();  // steady angles of attack: the reference of the unsteady-lift lag states
    if (!cd)
        for (const auto& strip : bs.prop->force.front()->evaluate(s, st.eta, std::vector<double>(n, 0.0), true).strips)
            st.alpha.push_back(strip.alpha);
    out.eta = st.eta;
    // loads: N identical blades in axial flow, all in one system
    std::vector<int> all(m.prop.n_blades);
    for (int k = 0; k < m.prop.n_blades; ++k) all[k] = k;
    PropellerSystem b(m.prop, m.data, m.set, all, HubMotion::none(), st.eta, cd);
    b.setAlphaRef(st.alpha);
    b.setInducedVelocity(st.vi);
    b.system.prescribe(b.state);
    b.system.realize(b.state, Stage::Acceleration);
    std::array<double, 6> load = b.hubLoads(b.state);
    if (cd) {
        out.strips = b.prop->chain.front()->strips(b.state);
        out.tip = b.prop->chain.front()->tip(b.state);
    } else {
        out.strips = b.prop->force.front()->evaluate(b.state, st.eta, std::vector<double>(n, 0.0), true).strips;
    }
    mirrorLoads(load);
    out.load = load;
    out.thrust = load[0];
    out.torque = -rotationSign(m.prop.rotation) * load[3];
    out.power = out.torque * m.prop.omega;
    for (const auto& st : out.strips) {
        out.max_abs_cl = std::max(out.max_abs_cl, std::abs(st.cl));
        out.stalled = out.stalled || st.at_cl_max;
    }
    for (int k = 0; k < n; ++k) {
        out.tip[0] += m.data.tip_flap[k] * st.eta[k];
        out.tip[1] += m.data.tip_lag[k] * st.eta[k];
        out.tip[2] += m.data.tip_torsion[k] * st.eta[k];
    }
    return st;
}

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
    std::vector<int> all(m.prop.n_blades);
    for (int k = 0; k < m.prop.n_blades; ++k) all[k] = k;
    PropellerSystem b(m.prop, m.data, m.set, all, hm, st.eta, m.chain.get());
    b.setAlphaRef(st.alpha);
    b.setInducedVelocity(st.vi);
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

namespace {
// The states CVODE integrates (StepPolicy::Bdf) and linearize() perturbs: the free entries of the System's Y = [q u z], everything but the
// prescribed carrier (Bushing) and hub (Pin): the chain blades' joint angles (rad) and joint speeds (rad/s), the
// modal blades' z states (modal coordinates, rates and lag states, already scaled: SimSettings::eta_unit,
// alpha_unit). The joint angles and speeds are scaled alike, x = (y - y_steady) / eta_unit, y_steady the
// state the run starts from (the steady state), so that the tolerances apply to the response as they do to the
// modal states (unscaled, the steady joint angles would set the relative tolerance). Ordered blade by blade,
// `block` states per blade: under the prescribed hub motion the blades are dynamically independent, so the
// Jacobian of the right-hand side is block diagonal, `blocks` blocks of block x block.
struct FreeStates {
    std::vector<int> y;          // Y index of each CVODE state
    std::vector<double> ref;     // x = (Y[y] - ref) / unit
    std::vector<double> unit;
    // the difference-quotient increment's floor sqrt(uround) typ (scaled units): joint angles the largest steady
    // joint angle of the blade, joint speeds that times the rotor speed; z states 0 (CVODE's own increment)
    std::vector<double> typ;
    int blocks = 0, block = 0;
};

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

// A direct linear solver for CVODE's Newton matrix I - gamma J with J block diagonal (FreeStates): each diagonal
// block of the dense matrix factorized by LU with partial pivoting, the entries outside the blocks ignored (zero).
struct BlockLu {
    int blocks = 0, m = 0, n = 0;
    std::vector<double> lu;  // block b: m x m, column-major, at b m^2
    std::vector<int> piv;

    static BlockLu* of(SUNLinearSolver S) { return static_cast<BlockLu*>(S->content); }
    static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
    static SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
    static int setup(SUNLinearSolver S, SUNMatrix A) {
        BlockLu& L = *of(S);
        const int m = L.m;
        const sunrealtype* a = SUNDenseMatrix_Data(A);  // column-major, n x n
        for (int b = 0; b < L.blocks; ++b) {
            double* c = &L.lu[static_cast<std::size_t>(b) * m * m];
            int* p = &L.piv[static_cast<std::size_t>(b) * m];
            const int o = b * m;
            for (int j = 0; j < m; ++j)
                for (int i = 0; i < m; ++i) c[j * m + i] = a[static_cast<std::size_t>(o + j) * L.n + o + i];
            for (int k = 0; k < m; ++k) {
                int r = k;
                for (int i = k + 1; i < m; ++i)
                    if (std::abs(c[k * m + i]) > std::abs(c[k * m + r])) r = i;
                p[k] = r;
                if (c[k * m + r] == 0.0) return SUNLS_LUFACT_FAIL;
                if (r != k)
                    for (int j = 0; j < m; ++j) std::swap(c[j * m + k], c[j * m + r]);
                const double inv = 1.0 / c[k * m + k];
                for (int i = k + 1; i < m; ++i) c[k * m + i] *= inv;
                for (int j = k + 1; j < m; ++j) {
                    const double f = c[j * m + k];
                    if (f != 0.0)
                        for (int i = k + 1; i < m; ++i) c[j * m + i] -= c[k * m + i] * f;
                }
            }
        }
        return SUNLS_SUCCESS;
    }
    static int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector rhs, sunrealtype) {
        BlockLu& L = *of(S);
        const int m = L.m;
        N_VScale(1.0, rhs, x);
        sunrealtype* v = N_VGetArrayPointer(x);
        for (int b = 0; b < L.blocks; ++b) {
            const double* c = &L.lu[static_cast<std::size_t>(b) * m * m];
            const int* p = &L.piv[static_cast<std::size_t>(b) * m];
            double* y = v + b * m;
            for (int k = 0; k < m; ++k) std::swap(y[k], y[p[k]]);  // the row swaps (whole rows, L included)
            for (int k = 0; k < m; ++k)                              // L (unit diagonal)
                for (int i = k + 1; i < m; ++i) y[i] -= c[k * m + i] * y[k];
            for (int k = m - 1; k >= 0; --k) {  // U
                y[k] /= c[k * m + k];
                for (int i = 0; i < k; ++i) y[i] -= c[k * m + i] * y[k];
            }
        }
        return SUNLS_SUCCESS;
    }
    static int free(SUNLinearSolver S) {
        delete of(S);
        S->content = nullptr;
        SUNLinSolFreeEmpty(S);
        return 0;
    }
};

// CVODE (SUNDIALS 6) BDF on the free states (FreeStates) of a System whose carrier and hub are prescribed
// (StepPolicy::Bdf). The Newton matrix from a block-diagonal difference-quotient Jacobian: column k of every
// blade's block in one right-hand side (`block` evaluations per Jacobian instead of one per state).
struct CvodeRun {
    SUNContext ctx = nullptr;
    void* mem = nullptr;
    N_Vector y = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver ls = nullptr;
    const MultibodySystem* system = nullptr;
    State* s = nullptr;
    FreeStates free;
    long jac_rhs = 0;   // right-hand sides of the Jacobians
    std::string error;  // an exception thrown inside the right-hand side
    ~CvodeRun() {
        if (ls) SUNLinSolFree(ls);
        if (A) SUNMatDestroy(A);
        if (y) N_VDestroy(y);
        if (mem) CVodeFree(&mem);
        if (ctx) SUNContext_Free(&ctx);
    }
    // the state at time t with the free entries of v, prescribed and realized to Acceleration
    void load(double t, N_Vector v) const {
        s->setTime(t);
        Vector& Y = s->updY();
        const sunrealtype* d = N_VGetArrayPointer(v);
        for (std::size_t k = 0; k < free.y.size(); ++k) Y[free.y[k]] = free.ref[k] + free.unit[k] * d[k];
        system->prescribe(*s);
        system->realize(*s, Stage::Acceleration);
    }
    static int rhs(sunrealtype t, N_Vector v, N_Vector vdot, void* user) {
        auto* r = static_cast<CvodeRun*>(user);
        try {
            r->load(t, v);
            const Vector& yd = r->s->getYDot();
            sunrealtype* o = N_VGetArrayPointer(vdot);
            for (std::size_t k = 0; k < r->free.y.size(); ++k) o[k] = yd[r->free.y[k]] / r->free.unit[k];
            return 0;
        } catch (const std::exception& e) {
            r->error = e.what();
            return -1;
        }
    }
    // The block-diagonal Jacobian by forward differences, the increments those of CVODE's own dense difference
    // quotient (cvLsDenseDQJac), max(sqrt(uround) |x_j|, min_inc / w_j) with w the error weights, but at least
    // sqrt(uround) typ_j: the scaled chain states are deviations from the steady state, and an increment set by
    // them alone would vanish in the round-off of the joint angles themselves.
    static int jac(sunrealtype t, N_Vector v, N_Vector fv, SUNMatrix J, void* user, N_Vector tmp1, N_Vector tmp2,
                   N_Vector tmp3) {
        auto* r = static_cast<CvodeRun*>(user);
        const int n = static_cast<int>(r->free.y.size()), m = r->free.block, nb = r->free.blocks;
        if (CVodeGetErrWeights(r->mem, tmp1) < 0) return -1;
        sunrealtype h = 0;
        CVodeGetCurrentStep(r->mem, &h);
        const sunrealtype uround = std::numeric_limits<sunrealtype>::epsilon(), srur = std::sqrt(uround);
        const sunrealtype fnorm = N_VWrmsNorm(fv, tmp1);
        const sunrealtype min_inc = fnorm != 0 ? 1000 * std::abs(h) * uround * n * fnorm : 1.0;
        const sunrealtype* w = N_VGetArrayPointer(tmp1);
        const sunrealtype* y0 = N_VGetArrayPointer(v);
        const sunrealtype* f0 = N_VGetArrayPointer(fv);
        N_VScale(1.0, v, tmp2);
        sunrealtype* yp = N_VGetArrayPointer(tmp2);
        const sunrealtype* fp = N_VGetArrayPointer(tmp3);
        SUNMatZero(J);
        sunrealtype* a = SUNDenseMatrix_Data(J);  // column-major
        std::vector<sunrealtype> inc(nb);
        for (int k = 0; k < m; ++k) {
            for (int b = 0; b < nb; ++b) {
                const int j = b * m + k;
                inc[b] = std::max({srur * std::abs(y0[j]), min_inc / w[j], srur * r->free.typ[j]});
                yp[j] = y0[j] + inc[b];
                inc[b] = yp[j] - y0[j];
            }
            const int flag = rhs(t, tmp2, tmp3, user);
            ++r->jac_rhs;
            if (flag != 0) return flag;
            for (int b = 0; b < nb; ++b) {
                const int j = b * m + k;
                for (int i = b * m; i < (b + 1) * m; ++i) a[static_cast<std::size_t>(j) * n + i] = (fp[i] - f0[i]) / inc[b];
                yp[j] = y0[j];
            }
        }
        return 0;
    }
    void check(int flag, const char* what) const {
        if (flag < 0)
            throw Error(fmt::format("CVODE (BDF) {} failed (flag {}){}", what, flag, error.empty() ? "" : ": " + error));
    }
    // the relative and absolute tolerances = accuracy, on the scaled states (FreeStates)
    void init(double t0, double accuracy) {
        const int n = static_cast<int>(free.y.size());
        if (SUNContext_Create(nullptr, &ctx) != 0) throw Error("CVODE: cannot create SUNContext");
        y = N_VNew_Serial(n, ctx);
        sunrealtype* d = N_VGetArrayPointer(y);
        for (int k = 0; k < n; ++k) d[k] = (s->getY()[free.y[k]] - free.ref[k]) / free.unit[k];
        mem = CVodeCreate(CV_BDF, ctx);
        if (!mem) throw Error("CVODE: cannot create the integrator");
        check(CVodeInit(mem, rhs, t0, y), "initialisation");
        check(CVodeSetUserData(mem, this), "user data");
        check(CVodeSStolerances(mem, accuracy, accuracy), "tolerances");
        A = SUNDenseMatrix(n, n, ctx);
        const bool blocked = free.blocks > 1;
        if (blocked) {
            ls = SUNLinSolNewEmpty(ctx);
            if (!ls) throw Error("CVODE: cannot create the linear solver");
            auto* L = new BlockLu;
            L->blocks = free.blocks;
            L->m = free.block;
            L->n = n;
            L->lu.resize(static_cast<std::size_t>(free.blocks) * free.block * free.block);
            L->piv.resize(static_cast<std::size_t>(free.blocks) * free.block);
            ls->content = L;
            ls->ops->gettype = BlockLu::type;
            ls->ops->getid = BlockLu::id;
            ls->ops->setup = BlockLu::setup;
            ls->ops->solve = BlockLu::solve;
            ls->ops->free = BlockLu::free;
        } else {
            ls = SUNLinSol_Dense(y, A, ctx);
        }
        check(CVodeSetLinearSolver(mem, ls, A), "linear solver");
        if (blocked) check(CVodeSetJacFn(mem, jac), "Jacobian");
        check(CVodeSetMaxNumSteps(mem, 10000000), "step limit");
    }
};
}  // namespace

PeriodicLinearization PropellerSimulation::linearize(int n_azimuth) const {
    const Impl& m = *impl_;
    constexpr int H = PeriodicLinearization::kMaxHarmonic;
    if (n_azimuth < 2 * H + 3) throw Error(fmt::format("linearize: need n_azimuth >= {} (got {})", 2 * H + 3, n_azimuth));
    const Steady& st = steady();
    // the hub input u = (q, q', q'') at the instant evaluated: a constant "motion" that returns it
    auto input = std::make_shared<std::array<double, 18>>();
    HubMotion hm;
    hm.eval = [input](double, double q[6], double qd[6], double qdd[6]) {
        for (int i = 0; i < 6; ++i) {
            q[i] = (*input)[i];
            qd[i] = (*input)[6 + i];
            qdd[i] = (*input)[12 + i];
        }
    };
    std::vector<int> all(m.prop.n_blades);
    for (int k = 0; k < m.prop.n_blades; ++k) all[k] = k;
    PropellerSystem b(m.prop, m.data, m.set, all, hm, st.eta, m.chain.get());
    b.setAlphaRef(st.alpha);
    b.setInducedVelocity(st.vi);
    State& s = b.state;
    const Vector y0 = s.getY();  // the steady state: chain joints at their equilibrium, zero speeds, z = 0
    // the free entries of Y, each once (FreeStates, unscaled): the chain joints' angles and speeds, then the z states
    const std::vector<int> freeY = freeStates(b, 1.0, m.prop.omega).y;
    // central-difference steps: 1e-6 rad and rad/s; the z states are scaled, z = (eta - eta_ss) / eta_unit and
    // (a - alpha_ss) / alpha_unit, so 1e-6 of eta and of a. The z entries come last, force by force (freeStates)
    std::vector<double> step(freeY.size(), 1e-6);
    std::size_t pos = freeY.size();
    for (const BladeForce* f : b.prop->force) pos -= f->numZ();
    for (const BladeForce* f : b.prop->force)
        for (int k = 0; k < f->numZ(); ++k) step[pos++] = k < 2 * f->d_.n_modes ? 1e-6 / m.set.eta_unit : 1e-6 / m.set.alpha_unit;
    const int nx = static_cast<int>(freeY.size());
    PeriodicLinearization L;
    L.nx = nx;
    L.omega = m.prop.omega;
    L.n_azimuth = n_azimuth;
    // x' (free entries of Y') and the hub loads at time t, state y, input *input
    std::vector<double> xd(nx);
    std::array<double, 6> load{};
    auto evaluate = [&](double t, const Vector& y) {
        s.setTime(t);
        s.updY() = y;
        b.setPiece(-1);  // the input changed at the same time: the blade forces' prescribed accelerations anew
        b.system.prescribe(s);
        b.system.realize(s, Stage::Acceleration);
        const Vector& yd = s.getYDot();
        for (int k = 0; k < nx; ++k) xd[k] = yd[freeY[k]];
        load = b.hubLoads(s);
        m.mirrorLoads(load);
        ++L.realizations;
    };
    const int M = n_azimuth;
    const double period = 2 * Pi / m.prop.omega;
    // samples of A, B, C, D (real) at t_j = j period / M
    std::vector<std::vector<double>> As(M), Bs(M), Cs(M), Ds(M);
    for (int j = 0; j < M; ++j) {
        const double t = period * j / M;
        input->fill(0.0);
        std::vector<double>& A = As[j];
        std::vector<double>& Bj = Bs[j];
        std::vector<double>& Cj = Cs[j];
        std::vector<double>& Dj = Ds[j];
        A.assign(static_cast<std::size_t>(nx) * nx, 0.0);
        Cj.assign(static_cast<std::size_t>(6) * nx, 0.0);
        Bj.assign(static_cast<std::size_t>(nx) * 18, 0.0);
        Dj.assign(6 * 18, 0.0);
        Vector y = y0;
        std::vector<double> xp(nx);
        std::array<double, 6> lp{};
        for (int k = 0; k < nx; ++k) {
            const double h = step[k];
            y[freeY[k]] = y0[freeY[k]] + h;
            evaluate(t, y);
            xp = xd;
            lp = load;
            y[freeY[k]] = y0[freeY[k]] - h;
            evaluate(t, y);
            y[freeY[k]] = y0[freeY[k]];
            for (int i = 0; i < nx; ++i) A[static_cast<std::size_t>(i) * nx + k] = (xp[i] - xd[i]) / (2 * h);
            for (int i = 0; i < 6; ++i) Cj[static_cast<std::size_t>(i) * nx + k] = (lp[i] - load[i]) / (2 * h);
        }
        for (int k = 0; k < 18; ++k) {
            const double h = 1e-6;  // m, rad; m/s, rad/s; m/s^2, rad/s^2
            (*input)[k] = h;
            evaluate(t, y0);
            xp = xd;
            lp = load;
            (*input)[k] = -h;
            evaluate(t, y0);
            (*input)[k] = 0.0;
            for (int i = 0; i < nx; ++i) Bj[static_cast<std::size_t>(i) * 18 + k] = (xp[i] - xd[i]) / (2 * h);
            for (int i = 0; i < 6; ++i) Dj[i * 18 + k] = (lp[i] - load[i]) / (2 * h);
        }
    }
    L.A = As[0];
    double amax = 0, adev = 0;
    for (double a : L.A) amax = std::max(amax, std::abs(a));
    for (int j = 1; j < M; ++j)
        for (std::size_t k = 0; k < L.A.size(); ++k) adev = std::max(adev, std::abs(As[j][k] - L.A[k]));
    L.a_variation = amax > 0 ? adev / amax : 0.0;
    // harmonics X_m = (1/M) sum_j X(t_j) e^{-i m Omega t_j}, m = -M/2..M/2 (those beyond H: the remainder)
    auto harmonic = [&](const std::vector<std::vector<double>>& X, int mh) {
        std::vector<std::complex<double>> c(X[0].size(), 0.0);
        for (int j = 0; j < M; ++j) {
            const std::complex<double> e = std::polar(1.0 / M, -2 * Pi * mh * j / M);
            for (std::size_t k = 0; k < c.size(); ++k) c[k] += e * X[j][k];
        }
        return c;
    };
    auto split = [&](const std::vector<std::complex<double>>& c, int rows, int cols, int stride, int off,
                     std::vector<std::complex<double>>& out) {  // columns off..off+cols-1 of a rows x stride block
        out.assign(static_cast<std::size_t>(rows) * cols, 0.0);
        for (int i = 0; i < rows; ++i)
            for (int k = 0; k < cols; ++k) out[static_cast<std::size_t>(i) * cols + k] = c[static_cast<std::size_t>(i) * stride + off + k];
    };
    auto largest = [](const std::vector<std::complex<double>>& v) {
        double x = 0;
        for (const auto& e : v) x = std::max(x, std::abs(e));
        return x;
    };
    for (int i = 0; i < 3; ++i) {
        L.B[i].resize(2 * H + 1);
        L.D[i].resize(2 * H + 1);
    }
    L.C.resize(2 * H + 1);
    // the largest kept and the largest dropped coefficient of B, C and D, the q', q'' blocks of B and D weighted by
    // Omega, Omega^2 (their weight in H near the rotor frequency: one unit per hub displacement); a block that is
    // physically zero (e.g. D of a rigid rotor in vacuum) then holds only round-off of the others' size
    std::array<double, 3> kept{}, dropped{};
    const int mtop = M / 2;
    std::vector<std::complex<double>> blk;
    for (int mh = -mtop; mh <= mtop; ++mh) {
        if (M % 2 == 0 && mh == -mtop) continue;  // the Nyquist harmonic once
        const auto hb = harmonic(Bs, mh), hc = harmonic(Cs, mh), hd = harmonic(Ds, mh);
        const bool keep = std::abs(mh) <= H;
        std::array<double, 3>& acc = keep ? kept : dropped;
        for (int i = 0; i < 3; ++i) {
            const double wt = std::pow(m.prop.omega, i);
            split(hb, nx, 6, 18, 6 * i, blk);
            acc[0] = std::max(acc[0], wt * largest(blk));
            if (keep) L.B[i][mh + H] = blk;
            split(hd, 6, 6, 18, 6 * i, blk);
            acc[2] = std::max(acc[2], wt * largest(blk));
            if (keep) L.D[i][mh + H] = blk;
        }
        acc[1] = std::max(acc[1], largest(hc));
        if (keep) L.C[mh + H] = hc;
    }
    for (int k = 0; k < 3; ++k)
        if (kept[k] > 0) L.harmonic_remainder = std::max(L.harmonic_remainder, dropped[k] / kept[k]);
    return L;
}


std::vector<HubLoadSample> PropellerSimulation::simulate(const HubMotion& motion, double t_end, double dt_out,
                                                         double t_first, SimulationStats* stats) const {
    const Impl& m = *impl_;
    if (!(dt_out > 0) || !(t_end >= 0)) throw Error("simulate: need dt_out > 0 and t_end >= 0");
    const Steady& st = steady();  // the run starts from the steady state
    const ChainBladeData* cd = m.chain.get();
    if (!(t_first >= 0) || t_first > t_end) throw Error("simulate: need 0 <= t_first <= t_end");
    const int ns = static_cast<int>(std::floor((t_end - t_first) / dt_out + 1e-9)) + 1;
    const int nb = m.prop.n_blades;
    // blade groups: one System per group, one thread per group (SimSettings::threads)
    const int ng = std::max(1, std::min(nb, m.set.threads > 0 ? m.set.threads
                                                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
    std::vector<std::vector<int>> groups(ng);
    for (int k = 0; k < nb; ++k) groups[k % ng].push_back(k);
    std::vector<std::vector<HubLoadSample>> per(ng, std::vector<HubLoadSample>(ns));
    std::vector<std::exception_ptr> errors(ng);  // each group's exception, passed on as it was thrown
    SimulationStats acc_stats;
    std::mutex stats_mutex;
    auto runGroup = [&](int g) {
        try {
            PropellerSystem b(m.prop, m.data, m.set, groups[g], motion, st.eta, cd);
            b.setAlphaRef(st.alpha);
            b.setInducedVelocity(st.vi);
            const bool first = groups[g].front() == 0;
            auto sample = [&](const State& s, int i) {
                HubLoadSample& hs = per[g][i];
                hs.t = t_first + i * dt_out;
                hs.load = b.hubLoads(s);
                if (first) hs.tip = b.prop->tip(s, m.data);
            };
            if (m.data.n_modes == 0 && !cd && !m.set.unsteady_lift) {  // rigid quasi-steady blades: no states
                for (int i = 0; i < ns; ++i) {
                    b.state.setTime(t_first + i * dt_out);
                    b.system.prescribe(b.state);
                    b.system.realize(b.state, Stage::Acceleration);
                    sample(b.state, i);
                }
                return;
            }
            if (m.set.step == StepPolicy::Bdf) {
                const std::vector<double>& br = motion.breaks;
                const double t_last = t_first + (ns - 1) * dt_out, eps = 1e-14 * std::max(1.0, t_last);
                std::size_t piece = 0;
                while (piece < br.size() && br[piece] <= b.state.getTime()) ++piece;
                b.setPiece(static_cast<int>(piece));
                State sc = b.state;
                CvodeRun cv;
                cv.system = &b.system;
                cv.s = &sc;
                cv.free = freeStates(b, m.set.eta_unit, m.prop.omega);
                cv.init(b.state.getTime(), m.set.accuracy);
                N_Vector yout = N_VClone(cv.y);
                SimulationStats cv_stats;  // this run's CVODE counters, summed over the smooth pieces
                auto addCvodeStats = [&]() {
                    long nst = 0, nfe = 0, nfels = 0, netf = 0;
                    CVodeGetNumSteps(cv.mem, &nst);
                    CVodeGetNumRhsEvals(cv.mem, &nfe);
                    CVodeGetNumLinRhsEvals(cv.mem, &nfels);
                    CVodeGetNumErrTestFails(cv.mem, &netf);
                    cv_stats.steps += nst;
                    cv_stats.attempts += nst + netf;
                    cv_stats.realizations += nfe + nfels;
                };
                double t = b.state.getTime();
                long samples = 0;
                int i = 0;
                while (i < ns) {
                    const double limit = piece < br.size() ? std::min(br[piece], t_last) : t_last;
                    cv.check(CVodeSetStopTime(cv.mem, limit), "stop time");
                    // the samples before the break from this piece (the one at the break starts the next piece),
                    // up to and including the last sample at the end
                    const bool end = limit >= t_last - eps;
                    for (; i < ns && (t_first + i * dt_out < limit - eps || (end && t_first + i * dt_out <= limit + eps)); ++i) {
                        const double ti = std::min(t_first + i * dt_out, limit);
                        if (ti > t + eps) cv.check(CVode(cv.mem, ti, yout, &t, CV_NORMAL), "step");
                        else cv.check(CVodeGetDky(cv.mem, ti, 0, yout), "interpolation");
                        cv.load(ti, yout);
                        sample(sc, i);
                        ++samples;
                    }
                    if (i == ns) break;
                    if (t < limit - eps) cv.check(CVode(cv.mem, limit, yout, &t, CV_NORMAL), "step to a break");
                    ++piece;  // the next smooth piece of the motion starts afresh at the break
                    b.setPiece(static_cast<int>(piece));
                    addCvodeStats();  // (CVodeReInit zeroes CVODE's counters)
                    cv.check(CVodeReInit(cv.mem, t, yout), "restart at a break");
                }
                addCvodeStats();
                N_VDestroy(yout);
                std::lock_guard<std::mutex> lock(stats_mutex);
                acc_stats.steps += cv_stats.steps;
                acc_stats.attempts += cv_stats.attempts;
                acc_stats.realizations += cv_stats.realizations + cv.jac_rhs + samples;
                return;
            }
            RungeKuttaMersonIntegrator integ(b.system);
            integ.setAccuracy(m.set.accuracy);
            State s;  // a sample's state realized to Acceleration (allocated once, refilled from the integrator)
            auto sampleFrom = [&](const State& si, int i) {
                if (si.getSystemStage() >= Stage::Acceleration) return sample(si, i);
                if (s.getSystemStage() < Stage::Model) s = si;  // the first sample: allocate
                s.setTime(si.getTime());
                s.updY() = si.getY();
                b.system.realize(s, Stage::Acceleration);
                sample(s, i);
            };
            auto addStats = [&]() {
                std::lock_guard<std::mutex> lock(stats_mutex);
                acc_stats.steps += integ.getNumStepsTaken();
                acc_stats.attempts += integ.getNumStepsAttempted();
                acc_stats.realizations += integ.getNumRealizations();
            };
            if (m.set.step == StepPolicy::Capped) {
                integ.setMaximumStepSize(dt_out);
                integ.setAllowInterpolation(false);  // step exactly to each sample
                integ.initialize(b.state);
                for (int i = 0; i < ns; ++i) {
                    const double t = t_first + i * dt_out;
                    while (integ.getTime() < t - 1e-14 * std::max(1.0, t)) integ.stepTo(t);
                    sampleFrom(integ.getState(), i);
                }
                addStats();
                return;
            }
            // Free stepping: the integrator's own steps (one per stepTo call), never past the next break of the
            // motion, where the next smooth piece starts afresh; each sample from the cubic Hermite interpolant of
            // the step containing it (the values and derivatives at the step's ends, as Simbody's own
            // interpolation, without its copy of the whole State per sample), realized in one reused State.
            const std::vector<double>& br = motion.breaks;
            const double t_last = t_first + (ns - 1) * dt_out, eps = 1e-14 * std::max(1.0, t_last);
            std::size_t piece = 0;
            while (piece < br.size() && br[piece] <= b.state.getTime()) ++piece;
            b.setPiece(static_cast<int>(piece));
            integ.setAllowInterpolation(false);
            integ.setReturnEveryInternalStep(true);
            integ.initialize(b.state);
            b.system.realize(integ.getState(), Stage::Acceleration);  // (no-op where the integrator has done it)
            double t0 = integ.getTime(), t1 = t0;
            Vector y0 = integ.getState().getY(), f0 = integ.getState().getYDot(), y1 = y0, f1 = f0, y;
            auto sampleAt = [&](int i) {
                const double t = t_first + i * dt_out;
                if (s.getSystemStage() < Stage::Model) s = integ.getState();  // the first sample: allocate
                if (std::abs(t - t1) <= eps) {
                    y = y1;
                } else {  // cubic Hermite on [t0, t1]
                    const double h = t1 - t0, th = (t - t0) / h, th2 = th * th, th3 = th2 * th;
                    const double a0 = 2 * th3 - 3 * th2 + 1, a1 = -2 * th3 + 3 * th2, b0 = h * (th3 - 2 * th2 + th),
                                 b1 = h * (th3 - th2);
                    y.resize(y0.size());
                    for (int k = 0; k < y0.size(); ++k) y[k] = a0 * y0[k] + a1 * y1[k] + b0 * f0[k] + b1 * f1[k];
                }
                s.setTime(t);
                s.updY() = y;
                b.system.prescribe(s);
                b.system.realize(s, Stage::Acceleration);
                sample(s, i);
            };
            int i = 0;
            while (i < ns) {
                while (i < ns && t_first + i * dt_out <= t1 + eps) sampleAt(i++);
                if (i == ns) break;
                const double limit = piece < br.size() ? std::min(br[piece], t_last) : t_last;
                integ.stepTo(limit);
                b.system.realize(integ.getState(), Stage::Acceleration);
                t0 = t1;
                y0 = y1;
                f0 = f1;
                t1 = integ.getTime();
                y1 = integ.getState().getY();
                f1 = integ.getState().getYDot();
                if (piece < br.size() && t1 >= br[piece] - eps) {
                    // at the break: the samples before it from this step, then the next piece from this state
                    while (i < ns && t_first + i * dt_out < t1 - eps) sampleAt(i++);
                    addStats();
                    integ.resetAllStatistics();
                    State sb = integ.getState();
                    ++piece;
                    b.setPiece(static_cast<int>(piece));
                    sb.setTime(sb.getTime());  // invalidates everything realized with the previous piece
                    integ.initialize(sb);
                    b.system.realize(integ.getState(), Stage::Acceleration);
                    t0 = t1 = integ.getTime();
                    y0 = y1 = integ.getState().getY();
                    f0 = f1 = integ.getState().getYDot();
                }
            }
            addStats();
        } catch (...) {
            errors[g] = std::current_exception();
        }
    };
    if (ng == 1) {
        runGroup(0);
    } else {
        std::vector<std::thread> threads;
        for (int g = 0; g < ng; ++g) threads.emplace_back(runGroup, g);
        for (auto& t : threads) t.join();
    }
    for (const auto& e : errors)
        if (e) rethrowWithContext(e, "simulate");
    if (stats) *stats = acc_stats;
    std::vector<HubLoadSample> out(ns);
    for (int i = 0; i < ns; ++i) {
        out[i].t = per[0][i].t;
        out[i].tip = per[0][i].tip;
        for (int g = 0; g < ng; ++g)
            for (int j = 0; j < 6; ++j) out[i].load[j] += per[g][i].load[j];
        m.mirrorLoads(out[i].load);
    }
    return out;
}

}  // namespace whirl::sim

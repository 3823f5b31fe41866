// Time-domain 2-DOF pylon + propeller with free hub motion (SimTK translation unit: no Eigen here,
// SPEC §9). See whirl/sim/pylon_sim.hpp for the model.
//   Ground --Universal (frame F at the pivot: x_F = y_P, y_F = z_P; q = [theta, psi])--> pylon
//   pylon --Pin about x_P at the hub centre, Motion -Omega t--> hub (+ thin disc I_p,add) --> blades
#include "whirl/sim/pylon_sim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Simbody.h>
#include <fmt/format.h>

#include "propeller_assembly.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

namespace {
constexpr double kDiscMass = 1e-3;  // kg, token mass of the I_p,add disc (at the hub centre)

// m (|p|^2 1 - p p^T), entry by entry (GCC's -Warray-bounds misreads SimTK's scalar Mat33 constructors)
Mat33 pointInertia(const SimTK::Vec3& p, double m) {
    const double pp = dot(p, p);
    return Mat33(m * (pp - p[0] * p[0]), -m * p[0] * p[1], -m * p[0] * p[2],  //
                 -m * p[1] * p[0], m * (pp - p[1] * p[1]), -m * p[1] * p[2],  //
                 -m * p[2] * p[0], -m * p[2] * p[1], m * (pp - p[2] * p[2]));
}

struct PylonSystem {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Universal pylon;
    std::unique_ptr<PropellerAssembly> prop;
    State state;

    // p: the minus_x propeller with the disc on its hub; pylon_mp: the pylon body (about the pivot)
    PylonSystem(const PropellerDefinition& p, const ModalBladeData& d, const SimSettings& set, const PylonDefinition& py,
                const std::vector<double>& eta, const std::vector<double>& alpha, const ChainBladeData* cd,
                const MassProperties& pylon_mp) {
        const Rotation R_PF(UnitVec3(0, 1, 0), XAxis, SimTK::Vec3(0, 0, 1), YAxis);  // x_F = y_P, y_F = z_P
        const double a = py.pivot_distance;
        pylon = MobilizedBody::Universal(matter.Ground(), Transform(R_PF, SimTK::Vec3(-a, 0, 0)), Body::Rigid(pylon_mp),
                                         Transform(R_PF, SimTK::Vec3(0)));
        Force::MobilityLinearSpring(forces, pylon, MobilizerUIndex(0), py.k_theta, 0.0);
        Force::MobilityLinearSpring(forces, pylon, MobilizerUIndex(1), py.k_psi, 0.0);
        if (py.damping_theta > 0) Force::MobilityLinearDamper(forces, pylon, MobilizerUIndex(0), py.damping_theta);
        if (py.damping_psi > 0) Force::MobilityLinearDamper(forces, pylon, MobilizerUIndex(1), py.damping_psi);
        std::vector<int> all(p.n_blades);
        for (int k = 0; k < p.n_blades; ++k) all[k] = k;
        prop = std::make_unique<PropellerAssembly>(matter, forces, pylon, Transform(SimTK::Vec3(a, 0, 0)), p, d, set, all,
                                                   cd ? eta : std::vector<double>(d.n_modes, 0.0), alpha, std::vector<double>(),
                                                   cd, nullptr);
        state = system.realizeTopology();
        if (cd) prop->initState(state, eta);
    }
};

double elapsed(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

struct PylonSimulation::Impl {
    PropellerDefinition prop;  // as given
    PropellerDefinition model; // as simulated: minus_x, with the disc I_p,add on the hub
    SimSettings set;
    PylonDefinition pylon;
    ModalBladeData data;
    std::unique_ptr<ChainBladeData> chain;
    SteadyState steady;
    std::vector<double> alpha_ss;
    PylonMassProperties mp;
    MassProperties pylon_mp;
    bool mirror = false;
};

PylonSimulation::PylonSimulation(const PropellerDefinition& prop, const SimSettings& settings, const PylonDefinition& pylon)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    if (settings.blades == BladeModel::Modal)
        throw Error("pylon simulation: modal blades need a prescribed hub; use rigid or chain blades for the free pylon");
    if (!(pylon.pivot_distance > 0) || !(pylon.k_theta > 0) || !(pylon.k_psi > 0) || !(pylon.i_theta > 0) || !(pylon.i_psi > 0) ||
        !(pylon.added_polar_inertia >= 0) || !(pylon.damping_theta >= 0) || !(pylon.damping_psi >= 0))
        throw Error("pylon simulation: need pivot distance, stiffnesses and inertias > 0, added polar inertia and damping >= 0");
    m.prop = prop;
    m.set = settings;
    m.pylon = pylon;
    m.mirror = prop.rotation == RotationSense::PlusX;
    m.model = prop;
    m.model.rotation = RotationSense::MinusX;  // plus_x: the mirror image (see the header)
    // steady state with the hub at rest: the start of the free response (chain: the joint angles, the same
    // for both senses: PropellerSimulation simulates plus_x as this mirror image too; loads in the given sense)
    {
        PropellerSimulation ps(prop, settings);
        m.steady = ps.solveSteady();
    }
    for (const auto& st : m.steady.strips) m.alpha_ss.push_back(st.alpha);
    m.data = buildModalBlade(prop.blade, prop.aero, prop.collectiveFor(settings.pitch_075), prop.omega, 0);
    if (settings.blades == BladeModel::Chain) m.chain = std::make_unique<ChainBladeData>(prepareChainBlade(m.model, settings));
    // the simulated propeller: the disc I_p,add on the hub (polar I_p,add, transverse I_p,add / 2, a token
    // mass kDiscMass at the hub centre: Simbody rejects inertia without mass), spinning with it
    m.model.extra_polar_inertia += pylon.added_polar_inertia;
    m.model.hub.transverse_inertia += 0.5 * pylon.added_polar_inertia;
    m.model.hub.mass += kDiscMass;
    // mass properties as modelled (undeformed, zero azimuth), summed from the Simbody bodies
    const ChainBladeData* cd = m.chain.get();
    const MassProperties placeholder(1.0, SimTK::Vec3(0), Inertia(1.0));
    {
        const std::vector<double> zero(cd ? 3 * settings.n_segments : 0, 0.0);
        PylonSystem ps(m.model, m.data, m.set, m.pylon, zero, m.alpha_ss, cd, placeholder);
        State s = ps.state;
        ps.system.realize(s, Stage::Position);
        double mass = 0;
        Mat33 I_hub = pointInertia(SimTK::Vec3(0, 0, 0), 0.0), I_piv = I_hub;  // zero
        const SimTK::Vec3 pivot(-pylon.pivot_distance, 0, 0);
        for (MobilizedBodyIndex b(2); b < ps.matter.getNumBodies(); ++b) {  // 0 Ground, 1 pylon
            const MobilizedBody& mb = ps.matter.getMobilizedBody(b);
            const MassProperties mpG = mb.expressMassPropertiesInGroundFrame(s);  // about the body origin, in G
            const SimTK::Vec3 o = mb.getBodyOriginLocation(s), c = mpG.getMassCenter();
            const double mb_mass = mpG.getMass();
            const Mat33 Ic = mpG.getInertia().toMat33() - pointInertia(c, mb_mass);
            I_hub += Ic + pointInertia(o + c, mb_mass);
            I_piv += Ic + pointInertia(o + c - pivot, mb_mass);
            mass += mb_mass;
        }
        // the propeller alone: without the disc
        const double Ia = pylon.added_polar_inertia, a = pylon.pivot_distance;
        m.mp.disc_transverse = 0.5 * Ia;
        m.mp.disc_mass = kDiscMass;
        m.mp.propeller_mass = mass - kDiscMass;
        m.mp.propeller_polar = I_hub[0][0] - Ia;
        m.mp.propeller_transverse = 0.5 * (I_hub[1][1] + I_hub[2][2]) - 0.5 * Ia;
        m.mp.propeller_pivot_theta = I_piv[1][1] - 0.5 * Ia - kDiscMass * a * a;
        m.mp.propeller_pivot_psi = I_piv[2][2] - 0.5 * Ia - kDiscMass * a * a;
        // the pylon body: the totals minus everything on the hub
        m.mp.pylon_theta = pylon.i_theta - I_piv[1][1];
        m.mp.pylon_psi = pylon.i_psi - I_piv[2][2];
    }
    if (!(m.mp.pylon_theta > 0) || !(m.mp.pylon_psi > 0))
        throw Error(fmt::format("pylon simulation: the propeller's inertia about the pivot ({:.4g}, {:.4g} kg m^2 with I_p,add/2) "
                                "exceeds the pylon totals I_theta = {:.4g}, I_psi = {:.4g} kg m^2",
                                m.mp.propeller_pivot_theta + m.mp.disc_transverse, m.mp.propeller_pivot_psi + m.mp.disc_transverse,
                                pylon.i_theta, pylon.i_psi));
    // pylon body: mass at the pivot (no effect without gravity), inertia about the pivot; its polar moment
    // (no roll freedom) only keeps the inertia physical
    const double Ixx = std::max(m.mp.pylon_theta, m.mp.pylon_psi);
    m.pylon_mp = MassProperties(1.0, SimTK::Vec3(0), Inertia(Ixx, m.mp.pylon_theta, m.mp.pylon_psi));
}

PylonSimulation::~PylonSimulation() = default;
const SteadyState& PylonSimulation::steady() const { return impl_->steady; }
const PylonMassProperties& PylonSimulation::massProperties() const { return impl_->mp; }
const PylonDefinition& PylonSimulation::pylon() const { return impl_->pylon; }
const SimSettings& PylonSimulation::settings() const { return impl_->set; }

PylonHistory PylonSimulation::simulate(const PylonInitial& init, double t_end, double dt_out, bool hub_loads) const {
    const Impl& m = *impl_;
    if (!(dt_out > 0) || !(t_end > 0)) throw Error("pylon simulation: need dt_out > 0 and t_end > 0");
    const auto t0 = std::chrono::steady_clock::now();
    PylonSystem ps(m.model, m.data, m.set, m.pylon, m.steady.eta, m.alpha_ss, m.chain.get(), m.pylon_mp);
    const double sg = m.mirror ? -1.0 : 1.0;  // mirror image: theta -> -theta, psi -> psi
    ps.pylon.setOneQ(ps.state, 0, sg * init.theta);
    ps.pylon.setOneQ(ps.state, 1, init.psi);
    ps.pylon.setOneU(ps.state, 0, sg * init.theta_dot);
    ps.pylon.setOneU(ps.state, 1, init.psi_dot);
    const int ns = static_cast<int>(std::floor(t_end / dt_out + 1e-9)) + 1;
    PylonHistory out;
    out.samples.resize(ns);
    RungeKuttaMersonIntegrator integ(ps.system);
    integ.setAccuracy(m.set.accuracy);
    integ.setMaximumStepSize(dt_out);
    integ.setAllowInterpolation(false);  // step exactly to each sample
    integ.initialize(ps.state);
    State s;
    for (int i = 0; i < ns; ++i) {
        const double t = i * dt_out;
        while (integ.getTime() < t - 1e-14 * std::max(1.0, t)) integ.stepTo(t);
        const State& si = integ.getState();
        PylonSample& o = out.samples[i];
        o.t = t;
        o.theta = sg * ps.pylon.getOneQ(si, 0);
        o.psi = ps.pylon.getOneQ(si, 1);
        o.theta_dot = sg * ps.pylon.getOneU(si, 0);
        o.psi_dot = ps.pylon.getOneU(si, 1);
        if (hub_loads) {
            std::array<double, 6> l;
            if (si.getSystemStage() >= Stage::Acceleration) {
                l = ps.prop->hubLoads(ps.matter, ps.pylon, si);
            } else {
                s = si;
                ps.system.realize(s, Stage::Acceleration);
                l = ps.prop->hubLoads(ps.matter, ps.pylon, s);
            }
            for (int j = 0; j < 6; ++j) o.load[j] = m.mirror ? kMirror[j] * l[j] : l[j];
        }
    }
    out.steps = integ.getNumStepsTaken();
    out.wall_s = elapsed(t0);
    return out;
}

ModalFitSettings pylonFitSettings(double dt_out) {
    ModalFitSettings s;
    s.pass_hz = 40;
    s.stop_hz = 100;
    s.attenuation_db = 120;
    s.decimate = std::max(1, static_cast<int>(std::floor(1.0 / (250.0 * dt_out) + 1e-9)));  // <= 250 Hz after decimation
    s.order = 0;
    s.sv_tolerance = 1e-7;
    return s;
}

WhirlFit fitWhirlModes(const PylonHistory& h, RotationSense sense, double a, const ModalFitSettings& s) {
    if (h.samples.size() < 3) throw Error("fitWhirlModes: too few samples");
    const double dt = h.samples[1].t - h.samples[0].t;
    std::vector<std::vector<double>> sig(2, std::vector<double>(h.samples.size()));
    for (std::size_t i = 0; i < h.samples.size(); ++i) {
        sig[0][i] = h.samples[i].theta;
        sig[1][i] = h.samples[i].psi;
    }
    WhirlFit out;
    out.fit = fitDampedModes(sig, dt, s);
    // candidates: oscillatory modes inside the pass band (poles beyond it fit what the filter left of the
    // blade-passage content or noise, e.g. a real negative pole at Nyquist)
    const double f_top = s.pass_hz > 0 ? s.pass_hz : 0.45 / (dt * s.decimate);
    auto whirlOf = [&](const FittedMode& fm) {
        WhirlMode w;
        w.f_hz = fm.f_hz;
        w.zeta = fm.zeta;
        w.sigma = fm.sigma;
        w.omega = fm.omega;
        w.amp_theta = std::abs(fm.amplitude[0]);
        w.amp_psi = std::abs(fm.amplitude[1]);
        // hub orbit: y = a psi, z = -a theta; sense about +x_P = sign of Im(Y conj Z) (omega > 0)
        const double orbit = std::imag(a * fm.amplitude[1] * std::conj(-a * fm.amplitude[0]));
        w.direction = orbit * rotationSign(sense) > 0 ? +1 : -1;
        return std::make_pair(w, fm.norm);
    };
    // the largest mode of each whirl direction: the backward and the forward whirl
    for (int dir : {-1, +1}) {
        double best = -1;
        WhirlMode pick;
        for (const auto& fm : out.fit.modes) {
            if (!(fm.omega > 0) || fm.f_hz > f_top) continue;
            const auto [w, norm] = whirlOf(fm);
            if (w.direction == dir && norm > best) {
                best = norm;
                pick = w;
            }
        }
        if (best > 0) out.whirl.push_back(pick);
    }
    std::sort(out.whirl.begin(), out.whirl.end(), [](const WhirlMode& x, const WhirlMode& y) { return x.f_hz < y.f_hz; });
    return out;
}

}  // namespace whirl::sim

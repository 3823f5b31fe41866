// The propeller assembly (propeller_assembly.hpp): hub, blades and their force elements on a carrier body.
// SimTK translation unit: no Eigen here.
#include "propeller_assembly.hpp"

#include "to_simtk.hpp"
#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

PropellerAssembly::PropellerAssembly(SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces, MobilizedBody& carrier,
                                     const Transform& X_CH, const PropellerDefinition& p, const ModalBladeData& d,
                                     const SimSettings& set, const std::vector<int>& blades, const std::vector<double>& eta_ref,
                                     const std::vector<double>& alpha_ref, const std::vector<double>& vi,
                                     const ChainBladeData* chain_data, const CarrierMotion* motion)
    : index(blades) {
    if (chain_data && set.inflow == Inflow::Momentum)
        throw Error("the momentum-inflow option is implemented for rigid and modal blades, not for chain blades");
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
        force.push_back(new BladeForce(forces, blade.back(), motion, d, p.aero, set, eta_ref, alpha_ref, vi));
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

}  // namespace whirl::sim

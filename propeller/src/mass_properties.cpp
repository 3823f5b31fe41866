// Mass properties of a blade and of the propeller from the reference description: exact integrals (8-point
// Gauss-Legendre per interval between stations) of the linearly interpolated sections.
#include "whirl/propeller/mass_properties.hpp"

#include <cmath>

#include "whirl/propeller/eigen.hpp"
#include "whirl/propeller/section_frame.hpp"

namespace whirl::propeller {

namespace {
// Inertia per unit length about the hub centre (B) of a section at radius r (mass props already in B).
Eigen::Matrix3d inertiaPerLength(const SectionMass& s, double r) {
    const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d mc = s.m * Eigen::Vector3d(s.cg[0], s.cg[1], s.cg[2]);
    const Eigen::Matrix3d Sig = toEigen(s.sigma);
    // int rho (|p|^2 I - p p^T), p = r e1 + s
    Eigen::Matrix3d I = s.m * r * r * (Eigen::Matrix3d::Identity() - e1 * e1.transpose());
    I += 2 * r * e1.dot(mc) * Eigen::Matrix3d::Identity() - r * (e1 * mc.transpose() + mc * e1.transpose());
    I += Sig.trace() * Eigen::Matrix3d::Identity() - Sig;
    return I;
}

// Gauss-Legendre 8 points on [0,1]
const double kGx[8] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751,
                       0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681};
const double kGw[8] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810,
                       0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881};
}  // namespace

BladeMassProperties bladeMassProperties(const BladeDefinition& blade, double collective) {
    BladeMassProperties p;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k + 1 < blade.stations.size(); ++k) {
        const double a = blade.stations[k].r, b = blade.stations[k + 1].r;
        for (int g = 0; g < 8; ++g) {
            const double r = a + (b - a) * kGx[g], w = (b - a) * kGw[g];
            const SectionMass s = massInB(blade.massAt(r), collective + blade.twistAt(r));
            p.mass += w * s.m;
            p.first_moment += w * s.m * r;
            I += w * inertiaPerLength(s, r);
        }
    }
    p.inertia_B = fromEigen3(I);
    return p;
}

PropellerMassProperties propellerMassProperties(const PropellerDefinition& prop, double collective) {
    PropellerMassProperties out;
    const BladeMassProperties bp = bladeMassProperties(prop.blade, collective);
    const Eigen::Matrix3d IB = toEigen(bp.inertia_B);
    Eigen::Matrix3d IP = Eigen::Matrix3d::Zero();
    const int N = prop.n_blades;
    for (int k = 0; k < N; ++k) {
        const double psi = 2 * kPi * k / N, c = std::cos(psi), s = std::sin(psi);
        Eigen::Matrix3d R;  // columns e1, e2, e3 of B in P (default sense)
        R.col(0) << 0, c, s;
        R.col(2) << -1, 0, 0;
        R.col(1) = R.col(2).cross(R.col(0));
        IP += R * IB * R.transpose();
    }
    if (prop.rotation == RotationSense::PlusX) {  // mirror image through the x-y plane of P
        const Eigen::Matrix3d F = Eigen::Vector3d(1, 1, -1).asDiagonal();
        IP = F * IP * F;
    }
    out.blade_mass = bp.mass;
    out.blades_polar = IP(0, 0);
    out.blades_transverse = IP(1, 1);
    if (prop.keep_polar_inertia && prop.blade.m_scale != 1.0) {
        BladeDefinition nominal = prop.blade;
        nominal.m_scale = 1.0;
        const BladeMassProperties bn = bladeMassProperties(nominal, collective);
        out.polar_compensation = N * (bn.inertia_B[2][2] - bp.inertia_B[2][2]);
    }
    IP(0, 0) += prop.hub.polar_inertia + out.polar_compensation;
    IP(1, 1) += prop.hub.transverse_inertia;
    IP(2, 2) += prop.hub.transverse_inertia;
    out.total_mass = N * bp.mass + prop.hub.mass;
    out.inertia_P = fromEigen3(IP);
    return out;
}

}  // namespace whirl::propeller

// Section properties from the section frame S into the blade frame B.
#include "whirl/propeller/section_frame.hpp"

#include "whirl/propeller/eigen.hpp"

namespace whirl::propeller {

namespace {
// Rotation from S to B: about e1 by -beta.
Eigen::Matrix3d rotationBS(double beta) { return Eigen::AngleAxisd(-beta, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
}  // namespace

SectionMass massInB(const SectionMass& s, double beta) {
    const Eigen::Matrix3d R = rotationBS(beta);
    SectionMass o;
    o.m = s.m;
    const Eigen::Vector3d c = R * Eigen::Vector3d(s.cg[0], s.cg[1], s.cg[2]);
    o.cg = {c[0], c[1], c[2]};
    o.sigma = fromEigen3(R * toEigen(s.sigma) * R.transpose());
    return o;
}

Mat6 stiffnessInB(const Mat6& C, double beta) {
    const Eigen::Matrix3d R = rotationBS(beta);
    Matrix6d Q = Matrix6d::Zero();
    Q.block<3, 3>(0, 0) = R;
    Q.block<3, 3>(3, 3) = R;
    return fromEigen(Q * toEigen(C) * Q.transpose());
}

}  // namespace whirl::propeller

// Orientation transforms of hub matrices: the sign matrices of classical HR matrices (thesis Eq. 4.12-4.15,
// App. A.1) and the general re-orientation H' = T H T^T (propeller.hpp).
#include "whirl/flutter/propeller.hpp"

namespace whirl::flutter {

Mat4d transformOmega() {
    Mat4d T;
    T << 1, -1, -1, 1,  //
        -1, 1, 1, -1,   //
        -1, 1, 1, -1,   //
        1, -1, -1, 1;
    return T;
}
Mat4d transformXY() {
    Mat4d T;
    T << 1, -1, 1, -1,  //
        -1, 1, -1, 1,   //
        1, -1, 1, -1,   //
        -1, 1, -1, 1;
    return T;
}
Mat4d transformFD() {
    Mat4d T;
    T << 1, 1, -1, -1,  //
        1, 1, -1, -1,   //
        -1, -1, 1, 1,   //
        -1, -1, 1, 1;
    return T;
}

Mat6d applyHrTransform(const Mat6d& A, const Mat4d& T) {
    Mat6d out = A;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out(kHrDofs[i], kHrDofs[j]) = A(kHrDofs[i], kHrDofs[j]) * T(i, j);
    return out;
}

Mat6c rotateHubMatrix(const Mat6c& H, const Eigen::Matrix3d& R) {
    Mat6d T = Mat6d::Zero();
    T.topLeftCorner<3, 3>() = R;
    T.bottomRightCorner<3, 3>() = R;
    return T.cast<cdouble>() * H * T.transpose().cast<cdouble>();
}

}  // namespace whirl::flutter

// The description's fixed-size arrays as Eigen matrices and back.
#include "whirl/propeller/eigen.hpp"

namespace whirl::propeller {

Matrix6d toEigen(const Mat6& m) {
    Matrix6d e;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) e(i, j) = m[i][j];
    return e;
}
Mat6 fromEigen(const Matrix6d& e) {
    Mat6 m{};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) m[i][j] = e(i, j);
    return m;
}
Eigen::Matrix3d toEigen(const Mat3& m) {
    Eigen::Matrix3d e;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e(i, j) = m[i][j];
    return e;
}

Mat3 fromEigen3(const Eigen::Matrix3d& e) {
    Mat3 m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = e(i, j);
    return m;
}

}  // namespace whirl::propeller

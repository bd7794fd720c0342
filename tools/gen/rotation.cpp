// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/rotation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace choreoseg::gen {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Eigen::Matrix3d rot_x_deg(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rot_y_deg(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rot_z_deg(double deg) {
    return Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d rotation_zxy(const EulerZxyDeg& e) {
    return rot_z_deg(e.z) * rot_x_deg(e.x) * rot_y_deg(e.y);
}

EulerZxyDeg euler_zxy(const Eigen::Matrix3d& r) {
    // From R = Rz Rx Ry: R(2,1) = sin x, R(0,1) = -sin z cos x, R(1,1) = cos z cos x,
    // R(2,0) = -cos x sin y, R(2,2) = cos x cos y.
    EulerZxyDeg e;
    e.x = std::asin(std::clamp(r(2, 1), -1.0, 1.0)) / kDeg;
    e.z = std::atan2(-r(0, 1), r(1, 1)) / kDeg;
    e.y = std::atan2(-r(2, 0), r(2, 2)) / kDeg;
    return e;
}

Eigen::Matrix3d mirror_x(const Eigen::Matrix3d& r) {
    const Eigen::Matrix3d m = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();
    return m * r * m;
}

}  // namespace choreoseg::gen

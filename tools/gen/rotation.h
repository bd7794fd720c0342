// SPDX-License-Identifier: GPL-3.0-or-later
// Rotations in the BVH convention we write: channels "Zrotation Xrotation Yrotation", in
// degrees, composing as R = Rz * Rx * Ry (the child is rotated by Ry first).
#pragma once

#include <Eigen/Core>

namespace choreoseg::gen {

struct EulerZxyDeg {
    double z = 0, x = 0, y = 0;
};

Eigen::Matrix3d rotation_zxy(const EulerZxyDeg& e);
// The inverse of rotation_zxy, for a proper rotation matrix (x in [-90, 90]).
EulerZxyDeg euler_zxy(const Eigen::Matrix3d& r);
// The rotation mirrored through the body's sagittal plane (x -> -x): what the right side
// does when the left does r.
Eigen::Matrix3d mirror_x(const Eigen::Matrix3d& r);

Eigen::Matrix3d rot_x_deg(double deg);
Eigen::Matrix3d rot_y_deg(double deg);
Eigen::Matrix3d rot_z_deg(double deg);

}  // namespace choreoseg::gen

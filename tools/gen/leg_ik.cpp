// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace choreoseg::gen {

namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// A locked-straight knee makes the IK singular; stay a hair short of it.
constexpr double kMaxReachFraction = 0.9995;
}  // namespace

LegRotations solve_leg(const Eigen::Vector3d& d, double l1, double l2) {
    // Swing the leg's plane sideways (about Z) so the target lies in it.
    const double abduct_deg = std::atan2(d.x(), -d.y()) * kRadToDeg;
    const Eigen::Vector3d p = rot_z_deg(abduct_deg).transpose() * d;  // p.x() == 0
    const double forward = p.z();
    const double down = -p.y();
    const double reach = std::min(std::hypot(forward, down), kMaxReachFraction * (l1 + l2));
    // Law of cosines: knee flexion, and the thigh's lead over the hip-ankle line.
    const double knee =
        std::numbers::pi -
        std::acos(std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2), -1.0, 1.0));
    const double lead =
        std::acos(std::clamp((l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach), -1.0, 1.0));
    const double line =
        std::atan2(forward, down);  // angle of the target from straight down, forward positive
    const double thigh_fwd = line + lead;
    // Rx(a) turns "down" towards -Z for a > 0, so a forward swing is a negative X rotation;
    // the knee folds the shin back, a positive X rotation.
    LegRotations r;
    r.up_leg = {abduct_deg, -thigh_fwd * kRadToDeg, 0.0};
    r.knee = {0.0, knee * kRadToDeg, 0.0};
    const Eigen::Matrix3d leg_world = rotation_zxy(r.up_leg) * rotation_zxy(r.knee);
    r.foot = euler_zxy(leg_world.transpose());
    return r;
}

}  // namespace choreoseg::gen

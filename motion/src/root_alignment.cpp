// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/root_alignment.h"

#include <cmath>

namespace choreoseg::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Eigen::Vector3d up_vector(Axis axis, double sign) {
    return Eigen::Vector3d::Unit(static_cast<int>(axis)) * (sign < 0 ? -1.0 : 1.0);
}

double heading_rad(const Eigen::Quaterniond& q, const Eigen::Vector3d& up) {
    // Twist about `up`: the quaternion (w, (v.up) up) normalised; its angle is the heading.
    const double along = q.vec().dot(up);
    double a = 2.0 * std::atan2(along, q.w());
    if (a > kPi) a -= 2.0 * kPi;
    if (a <= -kPi) a += 2.0 * kPi;
    return a;
}

RootTransform RootTransform::after(const RootTransform& first) const {
    // this(first(x)) = T2 (T1 (x - p1) + p1 + s1 - p2) + p2 + s2: a turn T2 T1 about p1, then a shift.
    RootTransform c;
    c.turn = (turn * first.turn).normalized();
    c.pivot = first.pivot;
    c.shift = turn * (first.pivot + first.shift - pivot) + pivot + shift - first.pivot;
    return c;
}

RootTransform align_root(const BvhPose& previous, const BvhPose& next, std::size_t root, const Eigen::Vector3d& up) {
    RootTransform t;
    const double turn = heading_rad(previous.rotations[root], up) - heading_rad(next.rotations[root], up);
    t.turn = Eigen::Quaterniond(Eigen::AngleAxisd(turn, up));
    t.pivot = next.translations[root];
    Eigen::Vector3d d = previous.translations[root] - next.translations[root];
    t.shift = d - d.dot(up) * up;  // along the floor only
    return t;
}

void apply_root_transform(const RootTransform& t, const std::vector<int>& parents, BvhPose& pose) {
    for (std::size_t j = 0; j < parents.size() && j < pose.rotations.size(); ++j) {
        if (parents[j] >= 0) continue;
        pose.translations[j] = t.apply_point(pose.translations[j]);
        pose.rotations[j] = t.apply_rotation(pose.rotations[j]);
    }
}

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
// Carrying a dancer's place and facing across a cut: the heading of the root (its turn about
// the up axis) and the rigid move, about the up axis and along the floor, that makes the next
// clip start where and facing the way the previous one ended.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "choreoseg/motion/bvh_pose.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

// The unit vector of an up axis with its sign (the body map's up_axis and up_sign).
Eigen::Vector3d up_vector(Axis axis, double sign);

// The twist of `rotation` about `up` (swing-twist decomposition), radians in (-pi, pi].
double heading_rad(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& up);

// x -> turn * (x - pivot) + pivot + shift for points; q -> turn * q for world rotations.
struct RootTransform {
    Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();

    Eigen::Vector3d apply_point(const Eigen::Vector3d& p) const { return turn * (p - pivot) + pivot + shift; }
    Eigen::Quaterniond apply_rotation(const Eigen::Quaterniond& q) const { return (turn * q).normalized(); }
    // This transform after `first`: (this o first)(x) = this(first(x)).
    RootTransform after(const RootTransform& first) const;
};

// The transform that moves `next` so its root stands over `previous`'s root (along the floor;
// the height stays next's own, it is part of the posture) and faces the same heading.
RootTransform align_root(const BvhPose& previous, const BvhPose& next, std::size_t root, const Eigen::Vector3d& up);

// Applies the transform to every ROOT joint of the pose (parents[j] < 0).
void apply_root_transform(const RootTransform& t, const std::vector<int>& parents, BvhPose& pose);

}  // namespace choreoseg::motion

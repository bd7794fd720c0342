// SPDX-License-Identifier: GPL-3.0-or-later
// Blending two poses of the same skeleton: joint rotations along the shortest great arc
// (slerp), translations linearly.
#pragma once

#include "choreoseg/motion/bvh_pose.h"

namespace choreoseg::motion {

// w = 0 gives a, w = 1 gives b. Throws std::invalid_argument when the joint counts differ.
BvhPose blend_poses(const BvhPose& a, const BvhPose& b, double w);

// A weight that rises from 0 to 1 over x in [0, 1] with zero slope at both ends
// (3x^2 - 2x^3), so a blend adds no velocity step where it starts or stops.
double smoothstep(double x);

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
// Two-bone leg inverse kinematics: the joint rotations that put the ankle at a target,
// with the knee bending forward and the foot kept flat. This is what makes a planted foot
// truly still while the body above it moves.
#pragma once

#include <Eigen/Core>

#include "gen/rotation.h"

namespace choreoseg::gen {

struct LegRotations {
    EulerZxyDeg up_leg;  // hip joint (UpLeg)
    EulerZxyDeg knee;    // Leg
    EulerZxyDeg foot;    // Foot: cancels the leg's rotation so the foot stays level, facing +Z
};

// `hip_to_ankle`: ankle target minus hip joint position, in the Hips frame (the pelvis is
// never rotated by the dancer). Targets out of reach are pulled in to just short of a
// straight leg.
LegRotations solve_leg(const Eigen::Vector3d& hip_to_ankle, double thigh_cm, double shin_cm);

}  // namespace choreoseg::gen

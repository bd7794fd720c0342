// SPDX-License-Identifier: GPL-3.0-or-later
// The procedural dancer's skeleton: a named, about 170 cm tall human in centimetres, Y up,
// facing +Z (so the dancer's left is +X), in a T-pose at zero rotation.
#pragma once

#include <Eigen/Core>

#include "choreoseg/motion/bvh_document.h"

namespace choreoseg::gen {

// Joint indices, in the depth-first order the BVH lists them.
enum SkeletonJoint : int {
    kHips,
    kSpine,
    kChest,
    kNeck,
    kHead,
    kLeftShoulder,
    kLeftArm,
    kLeftForeArm,
    kLeftHand,
    kRightShoulder,
    kRightArm,
    kRightForeArm,
    kRightHand,
    kLeftUpLeg,
    kLeftLeg,
    kLeftFoot,
    kLeftToeBase,
    kRightUpLeg,
    kRightLeg,
    kRightFoot,
    kRightToeBase,
    kJointCount
};

// Body measurements (cm); the skeleton's offsets are built from them.
struct BodyDims {
    double hip_half_width_cm = 9.0;  // hip joint from the pelvis centre, sideways
    double hip_drop_cm = 5.0;        // hip joint below the Hips root
    double thigh_cm = 42.0;
    double shin_cm = 40.0;
    double ankle_height_cm = 8.0;  // ankle above the floor when the foot is flat
    double toe_forward_cm = 12.0;
    double standing_hips_cm = 95.0;  // Hips height with straight legs: drop + thigh + shin + ankle
};

const BodyDims& body_dims();

// The hierarchy with channels (root: 3 positions + ZXY rotations; others: ZXY rotations)
// and an empty frame matrix.
motion::BvhDocument make_skeleton();

}  // namespace choreoseg::gen

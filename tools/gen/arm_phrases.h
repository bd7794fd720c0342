// SPDX-License-Identifier: GPL-3.0-or-later
// What each arm phrase does to the two arms, beat by beat.
#pragma once

#include "gen/choreography.h"
#include "gen/rotation.h"

namespace choreoseg::gen {

// One arm, described for the left side (the right side is its mirror image).
struct ArmAngles {
    double abduct_deg = 10.0;  // 0 = hanging down, 90 = out sideways, 180 = straight up
    double forward_deg = 5.0;  // swing forward (+Z) in the sagittal plane
    double elbow_deg = 15.0;   // flexion: 0 = straight arm
};

struct ArmsPose {
    ArmAngles left;
    ArmAngles right;  // as if it were a left arm: equal to `left` means mirror-symmetric
};

// The pose `beat_in_phrase` beats into a phrase. Every phrase starts and ends at rest
// with zero velocity, so primitives join without jumps.
ArmsPose arms_pose(ArmPhrase phrase, double beat_in_phrase);

// Joint rotations (Arm, ForeArm) for one arm; `left` false mirrors them for the right side.
struct ArmRotations {
    EulerZxyDeg arm;
    EulerZxyDeg fore_arm;
};
ArmRotations arm_rotations(const ArmAngles& a, bool left);

}  // namespace choreoseg::gen

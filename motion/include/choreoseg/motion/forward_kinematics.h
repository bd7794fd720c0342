// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

// World positions of every joint (End Sites omitted) in every frame, in the file's units.
// Rotations compose in exactly the order the CHANNELS line lists them (R = R1 * R2 * R3 for
// "CHANNELS ... R1 R2 R3"); a position channel replaces that axis of the joint's OFFSET, as
// Blender and MotionBuilder read it (Mixamo writes the offset itself into every joint's
// position channels, so adding would double every bone). The up axis and units are left at
// their defaults; resolve_body_map estimates them.
Motion forward_kinematics(const BvhDocument& doc);

}  // namespace choreoseg::motion

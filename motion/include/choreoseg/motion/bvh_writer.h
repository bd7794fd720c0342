// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <ostream>

#include "choreoseg/motion/bvh_document.h"

namespace choreoseg::motion {

// Writes a BVH that our reader, Blender and MotionBuilder load. Values are written with
// enough digits (%.9g) that read -> write -> read round-trips to well under 1e-6.
// Throws std::invalid_argument for a document that cannot be written (no joints,
// a parent after its child, a frame matrix whose width is not the channel count).
void write_bvh(const BvhDocument& doc, std::ostream& out);

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "choreoseg/motion/body_map.h"

namespace choreoseg::motion {

// Fills map.up_axis, up_sign, height and units from the mapped shoulders and ankles.
// Needs the required roles of `map` resolved.
void estimate_body_scale(const Motion& motion, BodyMap& map);

}  // namespace choreoseg::motion

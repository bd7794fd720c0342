// SPDX-License-Identifier: GPL-3.0-or-later
// Which side of the body each joint of the report's figure is on, for its colours: read from
// the body map the analysis used, not guessed from joint names, so a skeleton whose joints are
// numbered (Dance with Melody) or named in another language is coloured the same way.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "choreoseg/motion/body_map.h"

namespace choreoseg::report {

// One letter per joint: 'L', 'R' or 'C' (centre, or unknown). A joint the body map names is on
// its role's side; a joint below one (a hand below the wrist) is on that joint's side; a joint
// above joints of one side only (a clavicle above the shoulder) is on that side. `parents` is
// -1 for a root; empty when the layout has no hierarchy (then only mapped joints have a side).
std::string joint_sides(const std::vector<int>& parents, std::size_t joint_count,
                        const motion::BodyMap& map);

}  // namespace choreoseg::report

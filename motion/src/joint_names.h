// SPDX-License-Identifier: GPL-3.0-or-later
// Reading body-part meaning out of joint names across exporters' conventions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "choreoseg/motion/candidates.h"

namespace choreoseg::motion {

struct ParsedJointName {
    std::optional<Side> side;
    std::string base;  // lower case, namespace and side and separators removed: "forearm"
};

// "mixamorig:LeftForeArm" -> {Left, "forearm"}; "lhumerus" -> {Left, "humerus"};
// "upperarm_l" -> {Left, "upperarm"}; "Hips" -> {none, "hips"}.
ParsedJointName parse_joint_name(std::string_view name);

}  // namespace choreoseg::motion

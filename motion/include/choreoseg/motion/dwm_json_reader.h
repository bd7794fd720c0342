// SPDX-License-Identifier: GPL-3.0-or-later
// The "Dance with Melody" positions format (Tang, Jia, Mao, ACM MM 2018):
// {"length": N, "center": [[x,y,z]]*N, "skeletons": [[[x,y,z]]*23]*N}, absolute position =
// skeleton + center, Y up, centimetres, 25 fps per the upstream README.
#pragma once

#include <string>
#include <string_view>

#include "choreoseg/motion/motion.h"
#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

// The upstream README's frame rate. The waltz take DANCE_W_1 looks subsampled (about
// 5.9 fps, see shared/data/dance_with_melody/SOURCES.md): the file cannot tell, so the
// caller passes --fps when it knows better.
inline constexpr double kDwmDefaultFps = 25.0;
inline constexpr std::size_t kDwmJointCount = 23;

// Joint names for the 23-point layout, inferred from the upstream drawing script and the
// geometry (which side is left is not documented: the knees bend towards the side we call
// front in 73-95% of frames of the three files, which puts points 3-11 on the right).
const std::vector<std::string>& dwm_joint_names();

Motion read_dwm_json(const std::string& path, double fps = kDwmDefaultFps);
Motion parse_dwm_json(std::string_view text, const std::string& name_for_errors, double fps = kDwmDefaultFps);

}  // namespace choreoseg::motion

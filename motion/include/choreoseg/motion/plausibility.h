// SPDX-License-Identifier: GPL-3.0-or-later
// Checks that warn when the input is readable but probably not what it claims to be.
#pragma once

#include <string>
#include <vector>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"

namespace choreoseg::motion {

// A dancer has at least one foot at rest in most frames; below this fraction the speeds are
// implausible, usually because the frame rate is wrong (the Dance-with-Melody waltz: 25 fps
// claimed, about 6 fps real, rests in 5% of frames against 60-90% in every other take we have).
inline constexpr double kMinRestingFootFraction = 0.25;

// One-line human-readable warnings (empty when nothing looks wrong).
std::vector<std::string> plausibility_warnings(const MotionFeatures& features, const BodyMap& map,
                                               const DetectorParams& params = {});

// Fraction of frames in which the slower foot is below the contact speed.
double resting_foot_fraction(const MotionFeatures& features, const BodyMap& map, const FootstepParams& params = {});

}  // namespace choreoseg::motion

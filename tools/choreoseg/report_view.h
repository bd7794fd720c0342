// SPDX-License-Identifier: GPL-3.0-or-later
// Which way the report's two figure views look. The front view faces the dancer and the side
// view looks from the dancer's left, whichever horizontal axis the capture's dancer faced: a
// CMU take facing +X would otherwise show its profile as "front".
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/report_data.h"

namespace choreoseg::report {

// The dancer's mean facing over the take, read from the left-to-right vectors of the hips and
// shoulders. A dancer who turns so much that the mean means nothing (it is shorter than
// kMinFacingConsistency) is drawn facing the way they faced in their first frame.
// `y_up_positions` is frame-major (frame * joints + joint) * 3 + axis.
ViewAxes view_axes(const std::vector<float>& y_up_positions, std::size_t joint_count,
                   const motion::BodyMap& map);

// Below this length of the mean of the per-frame unit facings (1 = never turns, 0 = faces every
// way equally), the first frame's facing is used: a mean of opposite facings is noise.
inline constexpr double kMinFacingConsistency = 0.3;

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// --auto-offset: the audio time of mocap frame 0, estimated from the motion against the grid.
#pragma once

#include <functional>
#include <string>

#include "choreoseg/fusion/offset_estimation.h"
#include "choreoseg/motion/candidates.h"
#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::pipeline {

using WarningSink = std::function<void(const std::string&)>;

// Beats against beats: the offset that lays the dancer's grid on the heard one, taken (into
// offset_s) only when trusted; otherwise offset_s stays and one warning says why.
OffsetDecision decide_offset_on_heard_grid(const MusicGrid& heard, const MusicGrid& dancer,
                                           const fusion::OffsetSearch& search, double& offset_s,
                                           const WarningSink& warn);

// A grid built by hand is no music to align grids with: the dancer's motion beats and
// footfalls are put on its beats (the paper's setting). Throws InputError naming `take_path`
// when the take has neither.
OffsetDecision decide_offset_on_hand_grid(const MusicGrid& hand, const motion::MotionCandidates& candidates,
                                          const fusion::OffsetSearch& search, double& offset_s,
                                          const std::string& take_path);

}  // namespace choreoseg::pipeline

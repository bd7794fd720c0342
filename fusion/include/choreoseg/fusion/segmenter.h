// SPDX-License-Identifier: GPL-3.0-or-later
// The segmentation methods as pure functions of the grid, the motion candidates and the clocks.
#pragma once

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/method.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/fusion/segmentation.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/candidates.h"

namespace choreoseg::fusion {

// The parameters `method` runs with: the paper's (paper_params) for okada-paper, `params`
// for every other method. segment() applies it; callers that echo the settings ask it.
SegmentParams applied_params(Method method, const SegmentParams& params);

// Grid times are audio time; candidate frames are mocap frames; timeline.offset_s joins them.
// Throws std::invalid_argument for a grid that fails validate() or a timeline without frames.
Segmentation segment(const audio::BeatGrid& grid, const motion::MotionCandidates& candidates,
                     const Timeline& timeline, Method method, const SegmentParams& params = {});

// The same for a method given by its entry: its run function decides, on the paper's values
// when the entry says so (method_table() holds every shipped entry; a test may pass its own).
Segmentation segment(const audio::BeatGrid& grid, const motion::MotionCandidates& candidates,
                     const Timeline& timeline, const MethodInfo& method, const SegmentParams& params = {});

}  // namespace choreoseg::fusion

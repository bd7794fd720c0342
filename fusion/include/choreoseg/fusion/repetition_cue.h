// SPDX-License-Identifier: GPL-3.0-or-later
// The repetition cue on the beat grid: where a repeated stretch of the dance starts or ends
// (motion/repetition.h), read at the grid's beats on the mocap clock.
#pragma once

#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/refiner.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/shape_track.h"
#include "choreoseg/motion/repetition.h"

namespace choreoseg::fusion {

// One value per grid beat: the repetition change there, or a negative value for a beat
// outside the take (and for every beat when the pose track is empty).
std::vector<double> repetition_by_beat(const audio::BeatGrid& grid, const motion::ShapeTrack& shape,
                                       const Timeline& timeline, const motion::RepetitionParams& params);

// Bar lines that are not 8-counts and whose change reaches `threshold` become (or join)
// candidates with source Repetition. With `gate`, symmetry and footstep candidates off the
// 8-counts whose beat's change stays below `threshold` are dropped first.
void apply_repetition_cue(std::vector<Candidate>& candidates, const audio::BeatGrid& grid,
                          const std::vector<double>& change_by_beat, double threshold, bool gate);

}  // namespace choreoseg::fusion

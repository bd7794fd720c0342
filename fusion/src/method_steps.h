// SPDX-License-Identifier: GPL-3.0-or-later
// Steps more than one method takes: the 8-count starts, candidate times on the audio clock,
// the snapped footsteps and the footstep-interval rule (paper 4.4).
#pragma once

#include <algorithm>
#include <iterator>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/refiner.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/candidates.h"

namespace choreoseg::fusion {

// Every 8-count start of the grid, on its beat.
std::vector<Candidate> eight_count_candidates(const audio::BeatGrid& grid);

inline void append_candidates(std::vector<Candidate>& into, std::vector<Candidate> more) {
    into.insert(into.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

// The audio times of mocap events (anything with a `frame`), sorted.
template <class T>
std::vector<double> event_audio_times(const std::vector<T>& items, const Timeline& tl) {
    std::vector<double> out;
    out.reserve(items.size());
    for (const T& x : items) out.push_back(tl.audio_time_s(x.frame));
    std::sort(out.begin(), out.end());
    return out;
}

// Footstep candidates snapped to beats; the unsnappable ones are kept where they are.
std::vector<Candidate> refined_footsteps(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                                         const Timeline& tl, const SegmentParams& p);

// Paper 4.4, last step: a stretch of equal footstep intervals is one primitive. Its start is a
// boundary; inside it nothing but 8-counts cuts.
void apply_footstep_interval_rule(std::vector<Candidate>& c, const audio::BeatGrid& grid,
                                  const std::vector<Candidate>& footsteps, const SegmentParams& p);

}  // namespace choreoseg::fusion

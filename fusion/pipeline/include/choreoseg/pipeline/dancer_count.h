// SPDX-License-Identifier: GPL-3.0-or-later
// Counting the heard grid the way the dancer counts it. A choreographer sets the units on the
// dancer's count: where the dancer keeps the music's beat at half or double the tempo heard,
// or starts the 8-count on another beat than the one the bar analysis chose, the units follow
// the dancer. The motion grid's tempo level and count one are the better guesses there
// (docs/soundtrack-accuracy.md has the figures).
#pragma once

#include <optional>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/grid_sync.h"

namespace choreoseg::pipeline {

// The dancer's tempo as a multiple of the heard one: 0.5, 1 or 2 when sync.ratio is within
// `tolerance` (relative) of it, else nullopt (the two tempi are unrelated, or either is missing).
std::optional<double> dancer_tempo_level(const fusion::GridSync& sync, double tolerance);

// Re-counts the heard bars and 8-counts from the dancer's: every dancer 8-count start
// (mocap time + offset_s) that lies within tolerance_beats of a heard beat makes that beat an
// 8-count start, and the bars are counted in heard beats from it up to the next one (before
// the first, back from it). The heard beats stay. Returns by how many beats the first such
// start lies from the nearest 8-count start heard, in (-meter, meter] (0: they agreed), or
// nullopt when nothing was changed: the heard grid has no 8-count, the meters differ, or no
// dancer 8-count lands on a heard beat (at this offset the dancer's beats fall between the
// music's, or the take lies outside the music).
std::optional<long> follow_dancer_eight_counts(audio::BeatGrid& heard, const audio::BeatGrid& dancer, double offset_s,
                                               double tolerance_beats);

}  // namespace choreoseg::pipeline

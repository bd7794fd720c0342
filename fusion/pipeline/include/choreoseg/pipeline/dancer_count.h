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

// Moves the heard 8-counts (and bar lines) so that one starts on the heard beat nearest the
// dancer's first count one, `offset_s` + its mocap time. Returns by how many beats the 8-count
// starts moved, in (-meter, meter] (0: they already agreed), or nullopt when nothing was
// moved: either grid has no 8-count, the meters differ, or the count one lies more than
// `tolerance_beats` from every heard beat (at this offset the dancer's beats fall between the
// music's, or the one lies before or after the music).
std::optional<long> follow_dancer_count_one(audio::BeatGrid& heard, const audio::BeatGrid& dancer, double offset_s,
                                            double tolerance_beats);

}  // namespace choreoseg::pipeline

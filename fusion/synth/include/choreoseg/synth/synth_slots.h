// SPDX-License-Identifier: GPL-3.0-or-later
// The places a new song offers for primitives: its 8-counts (and the beats before the first
// and after the last), each a run of whole beats to fill.
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/core/beat_grid.h"

namespace choreoseg::fusion {

struct Slot {
    std::size_t first_beat = 0;  // index into the target grid's beats
    std::size_t beats = 0;       // the slot ends at beats[first_beat + beats]
    double start_s = 0.0;        // audio time
    double end_s = 0.0;
    bool eight_count = false;  // false for the pickup before the first 8-count and the tail after the last
};

// The runs between consecutive 8-count starts from the first beat at or after `from_s`, plus
// the pickup before the first 8-count start and the tail from the last one to the last beat.
// A grid without 8-counts is cut every eight beats from its first beat. Empty with < 2 beats.
std::vector<Slot> slots_from_grid(const audio::BeatGrid& grid, double from_s);

}  // namespace choreoseg::fusion

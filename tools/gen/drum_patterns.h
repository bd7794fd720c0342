// SPDX-License-Identifier: GPL-3.0-or-later
// One bar of each drum pattern as a list of hits on a (beat, fraction-of-beat) grid.
#pragma once

#include <vector>

#include "gen/music_synth.h"

namespace choreoseg::gen {

enum class Drum { kick, snare, hat_closed, hat_open };

struct DrumHit {
    int beat_in_bar;  // 0 = downbeat
    double frac;      // 0 = on the beat, 0.5 = the off-beat eighth (before swing)
    Drum drum;
    double gain;
};

// The hits of one bar of `pattern` in a bar of `meter` beats (patterns other than waltz
// repeat their first three beats in 3/4; waltz in 4/4 adds a fourth like its third).
std::vector<DrumHit> bar_hits(DrumPattern pattern, int meter);

// Moves a straight fraction of the beat to its swung place: 0.5 goes to `swing`, the
// halves on either side are stretched linearly, 0 and 1 stay put.
double swung(double frac, double swing);

}  // namespace choreoseg::gen

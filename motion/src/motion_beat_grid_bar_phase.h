// SPDX-License-Identifier: GPL-3.0-or-later
// Which beat of the bar is "one", from the dance's figures. Choreographers build a dance from
// figures of whole bars and reuse them: a repeated stretch begins and ends on a bar line, so
// the beats where repetition starts or stops (motion/repetition.h) fall on count one more often
// than on the other beats of the bar. A dancer who holds count one still and starts moving on
// "two" (a rumba or cha-cha breaks on two) is counted in a beat late by where the dancing
// starts; the figures' edges say where the bar lines are.
#pragma once

#include <vector>

namespace choreoseg::motion {

struct BarPhaseEvidence {
    // The beat of the bar (0..meter-1 beats after the current count one) whose beats score
    // highest on average.
    int beats_after_one = 0;
    // How far that beat's mean stands above the other beats' (a two-sample z-score on the
    // pooled spread): 0 when there is nothing to compare.
    double z = 0.0;
};

// change: one value per consecutive grid beat (the repetition change, motion/repetition.h);
// its first beat is left out (nothing before it to compare). one: the index of the beat count
// one sits on now (may lie before 0 or past the end: only its place in the bar matters).
BarPhaseEvidence repetition_bar_phase(const std::vector<double>& change, long one, int meter);

}  // namespace choreoseg::motion

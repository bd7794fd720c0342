// SPDX-License-Identifier: GPL-3.0-or-later
// Comparing a hand-entered BPM with the one heard in the music.
#pragma once

#include <string>

namespace choreoseg::audio {

// Relation of the estimate to the manual value: Double means estimate = 2 x manual.
enum class BpmRelation { Same, Double, Half, ThreeHalves, TwoThirds, Other };

const char* to_string(BpmRelation r);

struct BpmCheck {
    double manual_bpm = 0;
    double estimated_bpm = 0;  // 0 when no tempo was heard
    double ratio = 0;          // estimated / manual
    BpmRelation relation = BpmRelation::Other;
    bool agrees = false;  // relation == Same
};

// tolerance_pct applies to every relation: |ratio / r - 1| <= tolerance_pct / 100.
// A missing estimate (estimated_bpm <= 0) is relation Other and does not agree.
BpmCheck check_bpm(double manual_bpm, double estimated_bpm, double tolerance_pct = 2.0);

}  // namespace choreoseg::audio

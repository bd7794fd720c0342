// SPDX-License-Identifier: GPL-3.0-or-later
// Comparing a hand-entered BPM with the one heard in the music.
#pragma once

#include <string>
#include <vector>

namespace choreoseg::audio {

// A metrical level the music supports: a tempo candidate and the tempo-level model's
// probability for it (tempo_level_model.h). The heard tempo is the most probable one.
struct TempoLevel {
    double bpm = 0;
    double probability = 0;
};

// A given BPM that is not the heard tempo still agrees when it matches another level this
// probable: the music is ambiguous between them (a slow swing counted in halves, a fast one
// in wholes). Chosen by cross-validation on the GTZAN dev clips against their annotated BPM
// (docs/beat-accuracy.md, `--check-bpm`).
inline constexpr double kMinLevelProbability = 0.1;

// Relation of the estimate to the manual value: Double means estimate = 2 x manual.
enum class BpmRelation { Same, Double, Half, ThreeHalves, TwoThirds, Other };

const char* to_string(BpmRelation r);

struct BpmCheck {
    double manual_bpm = 0;
    double estimated_bpm = 0;  // 0 when no tempo was heard; the matching level when one matched
    double ratio = 0;          // estimated / manual
    BpmRelation relation = BpmRelation::Other;
    bool agrees = false;  // relation == Same
};

// tolerance_pct applies to every relation: |ratio / r - 1| <= tolerance_pct / 100.
// A missing estimate (estimated_bpm <= 0) is relation Other and does not agree.
// With `levels`, a manual value the estimate does not match but a level of at least
// `min_level_probability` does is Same, and estimated_bpm is that level's.
BpmCheck check_bpm(double manual_bpm, double estimated_bpm, double tolerance_pct = 2.0,
                   const std::vector<TempoLevel>& levels = {},
                   double min_level_probability = kMinLevelProbability);

}  // namespace choreoseg::audio

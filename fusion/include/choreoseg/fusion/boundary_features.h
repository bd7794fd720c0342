// SPDX-License-Identifier: GPL-3.0-or-later
// The evidence at each candidate boundary, as numbers a fitted model can weigh
// (boundary_model.h). `okada` computes these for every bar line inside the take and for every
// beat off the bar lines where a symmetry or footstep cue landed.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/refiner.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/shape_track.h"

namespace choreoseg::fusion {

// The local features, in this order (names as in the model file and the JSON dump).
enum class BoundaryFeature : std::size_t {
    EightCount,       // 1 on an 8-count start
    BarLine,          // 1 on a downbeat (8-counts included), 0 off the bar lines
    PhraseStart,      // 1 on an 8-count that starts a 32-count phrase (every 4th of the grid's)
    PhraseLastBar,    // 1 on the last bar line before a phrase start (a pickup into the phrase)
    Symmetry,         // 1 where a symmetry change landed (snapped, moved to a bar line within a beat)
    SymmetryStrength, // the largest |theta_R - theta_L| of those, / 180 degrees
    FootstepRule,     // 1 where a stretch of equal footstep intervals starts (paper 4.4)
    Footstep,         // 1 where a footstep landing snapped (after the interval rule)
    Repetition,       // the repetition change at the beat (motion/repetition.h), 0-1
    PoseChange,       // mean shape of the 2 beats after vs the 2 before, / the take's median
    SpeedChange,      // mean per-role speed of the 2 beats after vs the 2 before, / the median
    TripleMeter,      // 1 when the grid counts 3 beats a bar (a waltz's units are mostly one bar)
    Count
};
inline constexpr std::size_t kBoundaryFeatureCount = static_cast<std::size_t>(BoundaryFeature::Count);
using BoundaryFeatures = std::array<double, kBoundaryFeatureCount>;

// "eight_count", "bar_line", "phrase_start", ... in enum order.
const std::array<std::string_view, kBoundaryFeatureCount>& boundary_feature_names();

// One candidate boundary on a grid beat with its evidence.
struct BoundaryCandidate {
    std::size_t beat = 0;
    double audio_time_s = 0.0;
    std::vector<BoundarySource> sources;  // the cues that put it here (none for a bare bar line)
    BoundaryFeatures features{};
    // Filled by the decision (boundary_model.h).
    double beats_since_boundary = 0.0;  // to the previous accepted candidate (large for the first)
    double probability = 0.0;
    bool accepted = false;
};

// What the features are read from. `cues` are okada's refined cue candidates (symmetry,
// footstep, 8-count; on beats), `symmetry` the snapped symmetry changes with their strength,
// `stretch_start_beats` the beats where an equal-interval stretch starts, `repetition` the
// change per grid beat (empty or negative: none).
struct BoundaryEvidence {
    std::vector<Candidate> cues;
    std::vector<std::pair<std::size_t, double>> symmetry;  // (beat, theta_dif_deg)
    std::vector<std::size_t> stretch_start_beats;
    std::vector<double> repetition;
};

// Every bar line inside the take, plus each cue's beat off the bar lines, in beat order.
std::vector<BoundaryCandidate> boundary_candidates(const audio::BeatGrid& grid, const Timeline& timeline,
                                                   const motion::ShapeTrack& shape,
                                                   const BoundaryEvidence& evidence);

// Per grid beat: how much the pose and the per-role speed differ between the `window_beats`
// beats after it and those before it, each divided by its median over the take's beats (so 1
// is a typical change). Negative outside the take or without a shape track.
struct ChangeByBeat {
    std::vector<double> pose;
    std::vector<double> speed;
};
ChangeByBeat pose_and_speed_change(const audio::BeatGrid& grid, const Timeline& timeline,
                                   const motion::ShapeTrack& shape, int window_beats);

}  // namespace choreoseg::fusion

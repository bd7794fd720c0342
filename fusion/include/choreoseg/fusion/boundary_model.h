// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary decision of `okada`: a logistic model over the candidate's features
// (boundary_features.h) and the beats since the previous boundary, read left to right. The
// weights are fitted on Dance with Melody by tools/train/fit_boundary_model.py; the shipped ones
// are boundary_model_defaults.h, with their provenance.
#pragma once

#include <string>
#include <vector>

#include "choreoseg/fusion/boundary_features.h"
#include "choreoseg/fusion/boundary_sequence.h"

namespace choreoseg::fusion {

// A unit this many bars long since the previous boundary is about to end: ChoreoNet's units on
// this data are at most 2 bars long in 82% of cases (docs/segmentation-accuracy.md).
inline constexpr double kLongGapBars = 2.0;
// A boundary sooner than this after the previous one would make a unit shorter than a bar.
inline constexpr double kShortGapBars = 1.0;
// beats_since_boundary of the first candidate, which has no boundary before it.
inline constexpr double kNoPreviousBoundaryBeats = 1000.0;

struct BoundaryModel {
    std::string name;  // where the weights come from (the defaults: their fit's tag)
    double bias = 0.0;
    BoundaryFeatures weights{};
    double long_gap_weight = 0.0;   // bars since the previous boundary >= kLongGapBars
    double short_gap_weight = 0.0;  // bars since the previous boundary < kShortGapBars
    double threshold = 0.5;         // probability from which a candidate becomes a boundary
    // Decode the whole take at once with a unit-length prior (boundary_sequence.h) instead of
    // left to right.
    bool whole_take = false;
    SequencePrior sequence;
};

// The fitted model shipped with the program (boundary_model_defaults.h).
const BoundaryModel& default_boundary_model();

// A model file as tools/train/fit_boundary_model.py writes it:
// {"name": ..., "bias": b, "weights": {"eight_count": w, ...}, "long_gap": w, "short_gap": w,
//  "threshold": t}. Every feature must be named. Optionally "decoder": "whole_take" with
// "length_prior_weight": a and "length_log_prior": {"4": [[...], ...], "3": ...} (per meter,
// kEightCountHalfBars rows of kMaxUnitHalfBars + 1 numbers; the first of each row unused).
// Throws std::invalid_argument naming the file.
BoundaryModel read_boundary_model(const std::string& path);

struct DecisionOptions {
    double min_confidence = -1.0;  // a boundary's probability must reach this; < 0: the model's threshold
    int boundaries = 0;            // > 0: the threshold that yields this many boundaries instead
    double min_segment_beats = 2.0;  // no boundary sooner than this after the previous one
    int meter = 4;                   // beats per bar, for the gap in bars
    std::size_t eight_count_origin = 0;  // grid beat of an 8-count (the whole-take decoder's unit phase)
};

// The probability of one candidate given the bars since the previous boundary.
double boundary_probability(const BoundaryModel& model, const BoundaryFeatures& x, double bars_since_boundary);

// Left to right: each candidate's probability given the beats since the last accepted one; it
// is accepted when that reaches the threshold and the gap reaches min_segment_beats. A model
// with whole_take decodes by decide_whole_take instead, at the same threshold. Fills
// beats_since_boundary, probability and accepted. Candidates sorted by beat.
void decide_boundaries(std::vector<BoundaryCandidate>& candidates, const BoundaryModel& model,
                       const DecisionOptions& options);

}  // namespace choreoseg::fusion

// SPDX-License-Identifier: GPL-3.0-or-later
// The whole-take boundary decision: instead of accepting candidates left to right, choose the
// set of boundaries that maximises the evidence of its boundaries plus a prior on the lengths
// of the units between them (a semi-Markov decode, solved exactly by dynamic programming).
// Choreographic units have a strong length prior (mostly 1 or 2 bars, half-bar units in runs),
// which a left-to-right threshold cannot weigh against a later, stronger candidate.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "choreoseg/fusion/boundary_features.h"

namespace choreoseg::fusion {

// Unit lengths are counted in half bars, 1 .. kMaxUnitHalfBars (4 bars); longer units share
// the last bin: on Dance with Melody 390 of the 392 units are at most 4 bars long.
inline constexpr std::size_t kMaxUnitHalfBars = 8;
// Where a unit starts inside its 8-count, in half bars (0 = on the 8-count, 2 = its middle bar
// line): a unit starting half way through a bar is nearly always half a bar long.
inline constexpr std::size_t kEightCountHalfBars = 4;

// log P(length | start phase), index [phase][half bars]; index 0 of each row is unused.
// Centred per phase (its expected value under itself is 0), so a unit of typical length costs
// nothing and the prior's weight does not act as a penalty on the number of boundaries.
using UnitLengthLogPrior = std::array<std::array<double, kMaxUnitHalfBars + 1>, kEightCountHalfBars>;

// The half-bar bin of a unit `beats` long in a bar of `meter` beats (1 .. kMaxUnitHalfBars).
std::size_t unit_length_bin(double beats, int meter);

// The start phase (0 .. kEightCountHalfBars - 1) of a candidate at grid beat `beat` when the
// grid's 8-counts fall on beats eight_count_origin + k * 2 * meter.
std::size_t eight_count_phase(std::size_t beat, std::size_t eight_count_origin, int meter);

struct SequencePrior {
    double weight = 0.0;                      // of the log length prior against the boundaries' log-odds
    std::map<int, UnitLengthLogPrior> by_meter;  // a meter without an entry gets no prior
};

struct SequenceInput {
    double threshold = 0.5;          // a boundary's log-odds are counted against this probability's
    double min_segment_beats = 2.0;  // no unit shorter than this
    int meter = 4;
    std::size_t eight_count_origin = 0;  // grid beat of an 8-count, for the start phase
};

// The boundary set maximising, over its boundaries b_1 < ... < b_k,
//   sum_i [logit p(b_i | gap to b_{i-1}) - logit threshold] + weight * sum_{i>1} log P(b_i - b_{i-1} | phase of b_{i-1}),
// where p is the model's probability (boundary_model.h; the first boundary has no previous
// one). The empty set scores 0. Marks `accepted`, and fills beats_since_boundary and
// probability as the left-to-right decision does (given the previous accepted boundary).
// Candidates sorted by beat. Quadratic in the candidates (a take has about one per bar).
struct BoundaryModel;
void decide_whole_take(std::vector<BoundaryCandidate>& candidates, const BoundaryModel& model,
                       const SequencePrior& prior, const SequenceInput& input);

}  // namespace choreoseg::fusion

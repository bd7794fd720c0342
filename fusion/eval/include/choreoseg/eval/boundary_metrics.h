// SPDX-License-Identifier: GPL-3.0-or-later
// Boundary precision, recall and F1 with one-to-one matching (each truth boundary matches at
// most one prediction and vice versa; the matching is a maximum one).
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/core/beat_grid.h"

namespace choreoseg::fusion {

struct BoundaryScore {
    std::size_t truth = 0;
    std::size_t predicted = 0;
    std::size_t matched = 0;
    // As mir_eval does: 0 when there is nothing to divide by.
    double precision = 0.0;
    double recall = 0.0;
    double f1 = 0.0;
};

// A prediction p matches truth t when |p - t| <= tolerance_s[t's index].
BoundaryScore score_boundaries(const std::vector<double>& truth_s,
                               const std::vector<double>& predicted_s,
                               const std::vector<double>& tolerance_s);
BoundaryScore score_boundaries(const std::vector<double>& truth_s,
                               const std::vector<double>& predicted_s, double tolerance_s);

// Tolerance of tolerance_beats local beat periods at each truth time (grid needs two beats).
std::vector<double> beat_tolerances_s(const audio::BeatGrid& grid,
                                      const std::vector<double>& truth_s, double tolerance_beats);

}  // namespace choreoseg::fusion

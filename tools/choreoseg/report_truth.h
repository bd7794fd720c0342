// SPDX-License-Identifier: GPL-3.0-or-later
// Which truth boundary matched which prediction, for drawing matches and misses. The scores
// shown beside them come from fusion::score_boundaries; this only says which ones.
#pragma once

#include <optional>
#include <vector>

namespace choreoseg::report {

struct MatchMarks {
    std::vector<bool> truth_matched;
    std::vector<bool> predicted_matched;
    std::size_t matched = 0;
};

// A maximum one-to-one matching of points to windows [truth - tol, truth + tol]: windows in
// order of their right end each take the earliest free prediction inside them (the classic
// greedy that is optimal for points and intervals on a line). Inputs need not be sorted.
MatchMarks match_boundaries(const std::vector<double>& truth_s, const std::vector<double>& predicted_s,
                            const std::vector<double>& tolerance_s);

}  // namespace choreoseg::report

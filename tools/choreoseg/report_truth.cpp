// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_truth.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

namespace choreoseg::report {

MatchMarks match_boundaries(const std::vector<double>& truth, const std::vector<double>& pred,
                            const std::vector<double>& tol) {
    if (tol.size() != truth.size()) throw std::invalid_argument("one tolerance per truth boundary is needed");
    // The same slack fusion::score_boundaries allows, so both agree on edge cases.
    constexpr double kEdgeSlack_s = 1e-9;
    MatchMarks m;
    m.truth_matched.assign(truth.size(), false);
    m.predicted_matched.assign(pred.size(), false);
    std::vector<std::size_t> order(truth.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return truth[a] + tol[a] < truth[b] + tol[b]; });
    std::set<std::pair<double, std::size_t>> free;  // (time, index) of unmatched predictions
    for (std::size_t p = 0; p < pred.size(); ++p) free.insert({pred[p], p});
    for (std::size_t t : order) {
        auto it = free.lower_bound({truth[t] - tol[t] - kEdgeSlack_s, 0});
        if (it == free.end() || it->first > truth[t] + tol[t] + kEdgeSlack_s) continue;
        m.truth_matched[t] = true;
        m.predicted_matched[it->second] = true;
        ++m.matched;
        free.erase(it);
    }
    return m;
}

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/eval/boundary_metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace choreoseg::fusion {

BoundaryScore score_boundaries(const std::vector<double>& truth, const std::vector<double>& pred,
                               const std::vector<double>& tol) {
    if (tol.size() != truth.size())
        throw std::invalid_argument("one tolerance per truth boundary is needed");
    // Bipartite maximum matching by augmenting paths (Kuhn): boundary lists are a few hundred
    // long, and greedy nearest-first matching can lose a match that a re-assignment would keep.
    std::vector<std::vector<std::size_t>> adj(truth.size());
    for (std::size_t t = 0; t < truth.size(); ++t)
        for (std::size_t p = 0; p < pred.size(); ++p)
            if (std::fabs(pred[p] - truth[t]) <= tol[t] + 1e-9) adj[t].push_back(p);
    std::vector<long> owner(pred.size(), -1);
    std::vector<char> seen;
    std::function<bool(std::size_t)> augment = [&](std::size_t t) {
        for (std::size_t p : adj[t]) {
            if (seen[p]) continue;
            seen[p] = 1;
            if (owner[p] < 0 || augment(static_cast<std::size_t>(owner[p]))) {
                owner[p] = static_cast<long>(t);
                return true;
            }
        }
        return false;
    };
    BoundaryScore s;
    s.truth = truth.size();
    s.predicted = pred.size();
    for (std::size_t t = 0; t < truth.size(); ++t) {
        seen.assign(pred.size(), 0);
        if (augment(t)) ++s.matched;
    }
    if (s.predicted > 0)
        s.precision = static_cast<double>(s.matched) / static_cast<double>(s.predicted);
    if (s.truth > 0) s.recall = static_cast<double>(s.matched) / static_cast<double>(s.truth);
    if (s.precision + s.recall > 0.0)
        s.f1 = 2.0 * s.precision * s.recall / (s.precision + s.recall);
    return s;
}

BoundaryScore score_boundaries(const std::vector<double>& truth, const std::vector<double>& pred,
                               double tol_s) {
    return score_boundaries(truth, pred, std::vector<double>(truth.size(), tol_s));
}

std::vector<double> beat_tolerances_s(const audio::BeatGrid& grid, const std::vector<double>& truth,
                                      double tolerance_beats) {
    if (grid.beats.size() < 2)
        throw std::invalid_argument("a tolerance in beats needs a grid of at least two beats");
    std::vector<double> out;
    out.reserve(truth.size());
    for (double t : truth) out.push_back(tolerance_beats * *grid.beat_period_at(t));
    return out;
}

}  // namespace choreoseg::fusion

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary_sequence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "choreoseg/fusion/boundary_model.h"

namespace choreoseg::fusion {

namespace {
// Snapped candidates are whole beats apart; this keeps "exactly min_segment_beats" legal.
constexpr double kSequenceBeatEpsilon = 1e-6;
constexpr double kNoPath = -std::numeric_limits<double>::infinity();

double logit(double p) { return std::log(p / (1.0 - p)); }

// The model's log-odds of candidate `x` given the beats since the previous boundary.
double log_odds(const BoundaryModel& m, const BoundaryCandidate& x, double gap_beats, int meter) {
    const double p = boundary_probability(m, x.features, gap_beats / static_cast<double>(meter));
    return logit(std::clamp(p, 1e-300, 1.0 - 1e-16));
}
}  // namespace

std::size_t unit_length_bin(double beats, int meter) {
    const double half_bars = 2.0 * beats / static_cast<double>(std::max(1, meter));
    const double bin = std::floor(half_bars + 0.5);  // round half up, as the fit does
    return static_cast<std::size_t>(std::clamp(bin, 1.0, static_cast<double>(kMaxUnitHalfBars)));
}

std::size_t eight_count_phase(std::size_t beat, std::size_t origin, int meter) {
    const auto m = static_cast<std::size_t>(std::max(1, meter));
    const std::size_t span = 2 * m;
    const std::size_t r = ((beat % span) + span - (origin % span)) % span;
    return std::min(kEightCountHalfBars - 1, 2 * r / m);  // the half bar the beat lies in
}

void decide_whole_take(std::vector<BoundaryCandidate>& c, const BoundaryModel& m, const SequencePrior& prior,
                       const SequenceInput& in) {
    const std::size_t n = c.size();
    const int meter = std::max(1, in.meter);
    const double against = logit(std::clamp(in.threshold, 1e-9, 1.0 - 1e-9));
    const auto it = prior.by_meter.find(meter);
    const UnitLengthLogPrior* lp = it == prior.by_meter.end() ? nullptr : &it->second;
    // best[i]: the highest score of a boundary set whose last boundary is candidate i.
    std::vector<double> best(n, kNoPath);
    std::vector<std::ptrdiff_t> back(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        best[i] = log_odds(m, c[i], kNoPreviousBoundaryBeats, meter) - against;
        for (std::size_t j = 0; j < i; ++j) {
            const double gap = static_cast<double>(c[i].beat) - static_cast<double>(c[j].beat);
            if (gap < in.min_segment_beats - kSequenceBeatEpsilon) continue;
            double s = best[j] + log_odds(m, c[i], gap, meter) - against;
            if (lp) s += prior.weight * (*lp)[eight_count_phase(c[j].beat, in.eight_count_origin, meter)]
                                               [unit_length_bin(gap, meter)];
            if (s > best[i]) best[i] = s, back[i] = static_cast<std::ptrdiff_t>(j);
        }
    }
    for (BoundaryCandidate& x : c) x.accepted = false;
    std::ptrdiff_t last = -1;
    double top = 0.0;  // the empty set
    for (std::size_t i = 0; i < n; ++i)
        if (best[i] > top) top = best[i], last = static_cast<std::ptrdiff_t>(i);
    for (std::ptrdiff_t i = last; i >= 0; i = back[static_cast<std::size_t>(i)]) c[static_cast<std::size_t>(i)].accepted = true;
    // Each candidate's probability given the accepted boundary before it, as the left-to-right
    // decision reports it.
    bool any = false;
    double prev = 0.0;
    for (BoundaryCandidate& x : c) {
        const double gap = any ? static_cast<double>(x.beat) - prev : kNoPreviousBoundaryBeats;
        x.beats_since_boundary = gap;
        x.probability = boundary_probability(m, x.features, gap / static_cast<double>(meter));
        if (x.accepted) any = true, prev = static_cast<double>(x.beat);
    }
}

}  // namespace choreoseg::fusion

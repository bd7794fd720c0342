// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/offset_estimation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace choreoseg::fusion {

namespace {
// Mean kernel value of the events shifted by `offset`, each scored by its distance in local
// beat periods to the nearest beat; events outside the beats score nothing.
double alignment_score(const std::vector<double>& beats, const std::vector<double>& events, double offset,
                       double kernel_beats) {
    const double inv_two_var = 1.0 / (2.0 * kernel_beats * kernel_beats);
    const double lo = beats.front() - 0.5 * (beats[1] - beats[0]);
    const double hi = beats.back() + 0.5 * (beats.back() - beats[beats.size() - 2]);
    double sum = 0.0;
    auto it = beats.begin();
    for (double e : events) {  // events sorted: the lower bound only moves forward
        const double t = e + offset;
        if (t < lo || t > hi) continue;
        it = std::lower_bound(it, beats.end(), t);
        const auto i = static_cast<std::size_t>(it - beats.begin());
        double d, period;
        if (i == 0) {
            d = beats[0] - t;
            period = beats[1] - beats[0];
        } else if (i == beats.size()) {
            d = t - beats.back();
            period = beats.back() - beats[i - 2];
        } else {
            const double before = t - beats[i - 1];
            const double after = beats[i] - t;
            d = std::min(before, after);
            period = beats[i] - beats[i - 1];
        }
        const double x = d / period;
        sum += std::exp(-x * x * inv_two_var);
    }
    return sum / static_cast<double>(events.size());
}
}  // namespace

OffsetEstimate estimate_offset(const std::vector<double>& beats, const std::vector<double>& events_in,
                               const OffsetSearch& s) {
    if (beats.size() < 2) throw std::invalid_argument("offset estimation needs at least two audio beats");
    if (events_in.empty()) throw std::invalid_argument("offset estimation needs motion events");
    if (!(s.step_s > 0.0) || !(s.range_s >= 0.0) || !(s.kernel_beats > 0.0))
        throw std::invalid_argument("offset search: step, range and kernel must be positive");
    std::vector<double> events = events_in;
    std::sort(events.begin(), events.end());

    const auto steps = static_cast<long>(std::floor(s.range_s / s.step_s + 1e-9));
    std::vector<double> offsets, scores;
    offsets.reserve(static_cast<std::size_t>(2 * steps + 1));
    scores.reserve(offsets.capacity());
    for (long k = -steps; k <= steps; ++k) {
        const double o = s.center_s + static_cast<double>(k) * s.step_s;
        offsets.push_back(o);
        scores.push_back(alignment_score(beats, events, o, s.kernel_beats));
    }
    // Best score; among (near-)equal scores the offset nearest the centre, which is what a
    // caller who gives a centre expects when whole-beat shifts cannot be told apart.
    constexpr double kTieScore = 1e-9;
    std::size_t best = 0;
    for (std::size_t i = 1; i < scores.size(); ++i) {
        if (scores[i] > scores[best] + kTieScore ||
            (std::fabs(scores[i] - scores[best]) <= kTieScore &&
             std::fabs(offsets[i] - s.center_s) < std::fabs(offsets[best] - s.center_s)))
            best = i;
    }
    OffsetEstimate out;
    out.offset_s = offsets[best];
    out.score = scores[best];
    // Median beat period: "half a beat away" for the runner-up.
    std::vector<double> periods;
    for (std::size_t i = 1; i < beats.size(); ++i) periods.push_back(beats[i] - beats[i - 1]);
    std::nth_element(periods.begin(), periods.begin() + static_cast<long>(periods.size() / 2), periods.end());
    const double half_beat = 0.5 * periods[periods.size() / 2];
    bool any = false;
    for (std::size_t i = 0; i < scores.size(); ++i) {
        if (std::fabs(offsets[i] - out.offset_s) < half_beat) continue;
        if (!any || scores[i] > out.runner_up_score) {
            out.runner_up_score = scores[i];
            out.runner_up_offset_s = offsets[i];
            any = true;
        }
    }
    // Chance: the mean kernel value for a uniformly random beat phase in [-0.5, 0.5] beats.
    const double chance = s.kernel_beats * std::sqrt(2.0 * std::numbers::pi) *
                          std::erf(0.5 / (s.kernel_beats * std::numbers::sqrt2));
    out.confidence = std::clamp((out.score - chance) / (1.0 - chance), 0.0, 1.0);
    return out;
}

}  // namespace choreoseg::fusion

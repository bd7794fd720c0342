// SPDX-License-Identifier: GPL-3.0-or-later
#include "motion_beat_grid_bar_phase.h"

#include <algorithm>
#include <cmath>

namespace choreoseg::motion {

BarPhaseEvidence repetition_bar_phase(const std::vector<double>& change, long one, int meter) {
    BarPhaseEvidence out;
    if (meter < 2 || change.size() < 2 * static_cast<std::size_t>(meter) + 1) return out;
    std::vector<double> sum(static_cast<std::size_t>(meter), 0.0);
    std::vector<double> count(static_cast<std::size_t>(meter), 0.0);
    double total = 0.0, total_sq = 0.0, n = 0.0;
    for (std::size_t i = 1; i < change.size(); ++i) {
        const long from_one = static_cast<long>(i) - one;
        const auto k = static_cast<std::size_t>(((from_one % meter) + meter) % meter);
        sum[k] += change[i];
        count[k] += 1.0;
        total += change[i];
        total_sq += change[i] * change[i];
        n += 1.0;
    }
    const double mean = total / n;
    const double spread = std::sqrt(std::max(0.0, total_sq / n - mean * mean));
    if (!(spread > 0.0)) return out;
    double best_mean = -1.0;
    for (std::size_t k = 0; k < sum.size(); ++k) {
        if (count[k] < 1.0 || count[k] >= n) return out;
        if (sum[k] / count[k] > best_mean) {
            best_mean = sum[k] / count[k];
            out.beats_after_one = static_cast<int>(k);
        }
    }
    const auto b = static_cast<std::size_t>(out.beats_after_one);
    const double rest_n = n - count[b];
    const double rest_mean = (total - sum[b]) / rest_n;
    out.z = (best_mean - rest_mean) / (spread * std::sqrt(1.0 / count[b] + 1.0 / rest_n));
    return out;
}

}  // namespace choreoseg::motion

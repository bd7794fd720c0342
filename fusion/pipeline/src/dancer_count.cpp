// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/dancer_count.h"

#include <cmath>

namespace choreoseg::pipeline {

std::optional<double> dancer_tempo_level(const fusion::GridSync& sync, double tolerance) {
    if (!(sync.ratio > 0.0)) return std::nullopt;
    for (double level : {1.0, 0.5, 2.0})
        if (std::fabs(sync.ratio / level - 1.0) <= tolerance) return level;
    return std::nullopt;
}

std::optional<long> follow_dancer_count_one(audio::BeatGrid& heard, const audio::BeatGrid& dancer, double offset_s,
                                            double tolerance_beats) {
    if (heard.eight_count_indices.empty() || dancer.eight_count_indices.empty() || heard.meter != dancer.meter ||
        heard.meter < 1)
        return std::nullopt;
    const double count_one_s = dancer.beats[dancer.eight_count_indices.front()] + offset_s;
    const auto nearest = heard.nearest_beat(count_one_s);
    const auto period = heard.beat_period_at(count_one_s);
    if (!nearest || !period || std::fabs(heard.beats[*nearest] - count_one_s) > tolerance_beats * *period)
        return std::nullopt;
    const long cycle = 2L * heard.meter;
    const long before = static_cast<long>(heard.eight_count_indices.front()) % cycle;
    audio::pin_eight_count(heard, count_one_s);
    if (heard.eight_count_indices.empty()) return std::nullopt;
    const long after = static_cast<long>(heard.eight_count_indices.front()) % cycle;
    long moved = ((after - before) % cycle + cycle) % cycle;
    if (moved > cycle / 2) moved -= cycle;
    return moved;
}

}  // namespace choreoseg::pipeline

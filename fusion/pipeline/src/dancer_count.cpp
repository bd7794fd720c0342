// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/dancer_count.h"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace choreoseg::pipeline {

namespace {

// Heard beat indices that start one of the dancer's 8-counts: the heard beat nearest each
// dancer 8-count start, where it lies within tolerance_beats; ascending, no repeats.
std::vector<std::size_t> anchors_of(const audio::BeatGrid& heard, const audio::BeatGrid& dancer, double offset_s,
                                    double tolerance_beats) {
    std::vector<std::size_t> out;
    for (double t : dancer.eight_count_times()) {
        const double at = t + offset_s;
        const auto i = heard.nearest_beat(at);
        const auto period = heard.beat_period_at(at);
        if (!i || !period || std::fabs(heard.beats[*i] - at) > tolerance_beats * *period) continue;
        if (out.empty() || *i > out.back()) out.push_back(*i);
    }
    return out;
}

// Every `step`-th index from `anchor` back to 0 and on below `end`, ascending.
void count_from(std::size_t anchor, std::size_t step, std::size_t begin, std::size_t end,
                std::vector<std::size_t>& out) {
    for (std::size_t i = anchor; i < end; i += step)
        if (i >= begin) out.push_back(i);
}

}  // namespace

std::optional<double> dancer_tempo_level(const fusion::GridSync& sync, double tolerance) {
    if (!(sync.ratio > 0.0)) return std::nullopt;
    for (double level : {1.0, 0.5, 2.0})
        if (std::fabs(sync.ratio / level - 1.0) <= tolerance) return level;
    return std::nullopt;
}

std::optional<long> follow_dancer_eight_counts(audio::BeatGrid& heard, const audio::BeatGrid& dancer, double offset_s,
                                               double tolerance_beats) {
    if (heard.eight_count_indices.empty() || heard.meter != dancer.meter || heard.meter < 1) return std::nullopt;
    const auto anchors = anchors_of(heard, dancer, offset_s, tolerance_beats);
    if (anchors.empty()) return std::nullopt;
    const auto meter = static_cast<std::size_t>(heard.meter);
    const long cycle = 2L * heard.meter;
    // How far the first anchor lies from the nearest 8-count start heard there.
    long moved = cycle;
    for (std::size_t e : heard.eight_count_indices) {
        const long d = static_cast<long>(anchors.front()) - static_cast<long>(e);
        if (std::labs(d) < std::labs(moved)) moved = d;
    }
    moved = ((moved % cycle) + cycle) % cycle;
    if (moved > cycle / 2) moved -= cycle;

    // Bars and 8-counts counted from each anchor up to the next; before the first, counted
    // back from it; after the last, on to the end. A beat the tracker added or lost between
    // two anchors then costs one odd bar, not every bar after it.
    std::vector<std::size_t> down, eights;
    const std::size_t n = heard.beats.size();
    const std::size_t first = anchors.front() % meter, first_eight = anchors.front() % (2 * meter);
    count_from(first, meter, 0, anchors.front(), down);
    count_from(first_eight, 2 * meter, 0, anchors.front(), eights);
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        const std::size_t end = k + 1 < anchors.size() ? anchors[k + 1] : n;
        count_from(anchors[k], meter, anchors[k], end, down);
        count_from(anchors[k], 2 * meter, anchors[k], end, eights);
    }
    heard.downbeat_indices = std::move(down);
    heard.eight_count_indices = std::move(eights);
    return moved;
}

}  // namespace choreoseg::pipeline

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/repetition_cue.h"

#include <algorithm>

namespace choreoseg::fusion {

namespace {
bool contains_index(const std::vector<std::size_t>& sorted, std::size_t i) {
    return std::binary_search(sorted.begin(), sorted.end(), i);
}
}  // namespace

std::vector<double> repetition_by_beat(const audio::BeatGrid& grid, const motion::ShapeTrack& shape,
                                       const Timeline& tl, const motion::RepetitionParams& params) {
    std::vector<double> out(grid.beats.size(), -1.0);
    if (shape.frame_count() < 2) return out;
    // The beats inside the take are consecutive grid beats: [first, first + frames.size()).
    std::size_t first = grid.beats.size();
    std::vector<double> frames;
    for (std::size_t i = 0; i < grid.beats.size(); ++i) {
        const double t = tl.to_mocap_s(grid.beats[i]);
        if (!tl.contains(t)) continue;
        if (frames.empty()) first = i;
        frames.push_back(t * tl.fps);
    }
    const std::vector<double> change = motion::repetition_change(shape, frames, params);
    std::copy(change.begin(), change.end(), out.begin() + static_cast<std::ptrdiff_t>(first));
    return out;
}

void apply_repetition_cue(std::vector<Candidate>& c, const audio::BeatGrid& grid,
                          const std::vector<double>& change, double threshold, bool gate) {
    auto supported = [&](std::size_t beat) { return beat < change.size() && change[beat] >= threshold; };
    if (gate)
        std::erase_if(c, [&](const Candidate& x) {
            return !has_source(x, BoundarySource::EightCount) && !(x.beat && supported(*x.beat));
        });
    for (std::size_t d : grid.downbeat_indices) {
        if (contains_index(grid.eight_count_indices, d) || !supported(d)) continue;
        c.push_back({grid.beats[d], d, {BoundarySource::Repetition}});
    }
    c = merge_candidates(std::move(c));
}

}  // namespace choreoseg::fusion

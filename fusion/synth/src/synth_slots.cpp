// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/synth/synth_slots.h"

#include <algorithm>

namespace choreoseg::fusion {

namespace {
// Beats per 8-count when the grid has none marked: two bars of four.
constexpr std::size_t kEightCountBeats = 8;
}  // namespace

std::vector<Slot> slots_from_grid(const audio::BeatGrid& g, double from_s) {
    std::vector<Slot> out;
    if (g.beats.size() < 2) return out;
    const auto first = static_cast<std::size_t>(
        std::lower_bound(g.beats.begin(), g.beats.end(), from_s - 1e-9) - g.beats.begin());
    const std::size_t last = g.beats.size() - 1;
    if (first >= last) return out;
    std::vector<std::size_t> cuts;
    for (std::size_t i : g.eight_count_indices)
        if (i >= first && i <= last) cuts.push_back(i);
    if (g.eight_count_indices.empty())
        for (std::size_t i = first; i <= last; i += kEightCountBeats) cuts.push_back(i);
    std::vector<std::size_t> edges{first};
    for (std::size_t c : cuts)
        if (c > edges.back()) edges.push_back(c);
    if (edges.back() != last) edges.push_back(last);
    for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
        Slot s;
        s.first_beat = edges[k];
        s.beats = edges[k + 1] - edges[k];
        s.start_s = g.beats[s.first_beat];
        s.end_s = g.beats[edges[k + 1]];
        // An 8-count is a run that starts and ends on 8-count starts.
        const bool starts = std::find(cuts.begin(), cuts.end(), edges[k]) != cuts.end();
        const bool ends = std::find(cuts.begin(), cuts.end(), edges[k + 1]) != cuts.end();
        s.eight_count = starts && ends;
        out.push_back(s);
    }
    return out;
}

}  // namespace choreoseg::fusion

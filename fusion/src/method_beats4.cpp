// SPDX-License-Identifier: GPL-3.0-or-later
// beats4: a boundary every 4 beats (Kim et al. 2007, Fan et al. 2012), from the grid alone.
#include <algorithm>

#include "method_runs.h"

namespace choreoseg::fusion {

// In phase with the 8-counts (or the downbeats) so that beats8 is a subset.
std::vector<Candidate> run_beats4(const MethodInput& in, Segmentation&) {
    const audio::BeatGrid& grid = in.grid;
    std::size_t phase = 0;
    if (!grid.eight_count_indices.empty())
        phase = grid.eight_count_indices.front() % 4;
    else if (!grid.downbeat_indices.empty())
        phase = grid.downbeat_indices.front() % 4;
    std::vector<Candidate> out;
    for (std::size_t i = phase; i < grid.beats.size(); i += 4) {
        Candidate c{grid.beats[i], i, {BoundarySource::FourBeats}};
        if (std::binary_search(grid.eight_count_indices.begin(), grid.eight_count_indices.end(), i))
            c.sources.push_back(BoundarySource::EightCount);
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace choreoseg::fusion

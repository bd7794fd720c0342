// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-built grids and candidates for the fusion tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/boundary.h"
#include "choreoseg/fusion/boundary_features.h"
#include "choreoseg/motion/candidates.h"

namespace choreoseg::test {

// The grid beats of the candidates a decision accepted, in order.
inline std::vector<std::size_t> accepted_beats(const std::vector<fusion::BoundaryCandidate>& c) {
    std::vector<std::size_t> out;
    for (const auto& x : c)
        if (x.accepted) out.push_back(x.beat);
    return out;
}

// 120 bpm (0.5 s beats) from first_beat_s, 4/4, 8-counts on beats 0, 8, 16, ...
inline audio::BeatGrid grid_120(std::size_t beats = 64, double first_beat_s = 0.0) {
    audio::ManualGridSpec spec;
    spec.bpm = 120.0;
    spec.first_beat_s = first_beat_s;
    spec.end_s = first_beat_s + 0.5 * static_cast<double>(beats - 1);
    return audio::make_manual_grid(spec);
}

// Frame at 100 fps of a time given in beats of grid_120 (with no offset).
inline std::size_t frame_at_beat(double beat, double first_beat_s = 0.0, double fps = 100.0) {
    return static_cast<std::size_t>(std::lround((first_beat_s + 0.5 * beat) * fps));
}

inline motion::MotionCandidates empty_candidates(std::size_t frames, double fps = 100.0) {
    motion::MotionCandidates mc;
    mc.fps = fps;
    mc.frame_count = frames;
    return mc;
}

template <class B>
std::vector<std::size_t> beat_indices(const std::vector<B>& boundaries) {
    std::vector<std::size_t> out;
    for (const auto& b : boundaries) out.push_back(b.beat ? *b.beat : static_cast<std::size_t>(-1));
    return out;
}

inline bool has(const fusion::Boundary& b, fusion::BoundarySource s) {
    for (auto x : b.sources)
        if (x == s) return true;
    return false;
}

}  // namespace choreoseg::test

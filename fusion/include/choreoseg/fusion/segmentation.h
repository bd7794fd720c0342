// SPDX-License-Identifier: GPL-3.0-or-later
// A segmentation: the boundaries in time order and the segments between them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/boundary.h"
#include "choreoseg/fusion/boundary_features.h"
#include "choreoseg/fusion/timeline.h"

namespace choreoseg::fusion {

// Frames [start_frame, end_frame], both inclusive; segments tile the take without gaps.
struct Segment {
    double start_s = 0.0;  // mocap time
    double end_s = 0.0;
    std::size_t start_frame = 0;
    std::size_t end_frame = 0;
    double beats = 0.0;                     // length in beats of the grid (fractional off-grid)
    std::optional<std::size_t> start_beat;  // grid beat index of the start, when on a beat
    std::string label;
};

struct Segmentation {
    std::vector<Boundary> boundaries;  // strictly increasing frames
    std::vector<Segment> segments;
    // The evidence behind `okada`'s repetition boundaries: the change (0-1) at each grid beat,
    // negative outside the take. Empty when the cue did not run (another method, no shape
    // track, or the cue switched off).
    std::vector<double> repetition_change;
    // The learned decision's candidates with their features and probabilities (what
    // tools/train/fit_boundary_model.py fits on). Empty for the methods that decide by rules.
    std::vector<BoundaryCandidate> candidates;
};

// Cuts the take at the boundaries. A boundary on the last frame starts no segment.
std::vector<Segment> make_segments(const std::vector<Boundary>& boundaries,
                                   const Timeline& timeline, const audio::BeatGrid& grid);

// The fractional beat position of an audio time: beat index i at beats[i], linear between
// beats, extrapolated with the end periods outside. nullopt with fewer than two beats.
std::optional<double> beat_position(const audio::BeatGrid& grid, double audio_time_s);

}  // namespace choreoseg::fusion

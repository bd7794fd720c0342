// SPDX-License-Identifier: GPL-3.0-or-later
// The product of segmentation: boundaries that say why they exist, and the segments between.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace choreoseg::fusion {

// BarLine: a bar line the learned decision made a boundary on other evidence than these cues.
enum class BoundarySource { EightCount, Symmetry, Footstep, FourBeats, MotionBeat, Repetition, BarLine };

// The JSON spelling: "eight_count", "symmetry", "footstep", "four_beats", "motion_beat", "repetition", "bar_line".
const char* source_name(BoundarySource s);

struct Boundary {
    double time_s = 0.0;        // mocap time
    double audio_time_s = 0.0;  // time_s + offset_s
    std::size_t frame = 0;
    std::optional<std::size_t> beat;  // index into the grid's beats; nullopt for an unsnapped footstep
    std::vector<BoundarySource> sources;
    // The learned decision's probability that this is a boundary (0-1); nullopt for the methods
    // that decide by rules.
    std::optional<double> confidence;
};

}  // namespace choreoseg::fusion

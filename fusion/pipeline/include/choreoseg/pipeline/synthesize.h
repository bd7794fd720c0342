// SPDX-License-Identifier: GPL-3.0-or-later
// Synthesis as one call (Okada et al. section 5.2): a library of segmented takes and a
// target (a new song, or a silent grid) in; the planned, rendered and measured dance out.
// `choreoseg synth` reads the library, fills the request, and writes the result.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "choreoseg/synth/primitive_library.h"
#include "choreoseg/synth/synth_planner.h"
#include "choreoseg/synth/synth_quality.h"
#include "choreoseg/synth/synth_render.h"
#include "choreoseg/synth/synth_slots.h"
#include "choreoseg/pipeline/grid_for.h"

namespace choreoseg::pipeline {

enum class SynthOrder {
    Match,   // least join cost
    Random,  // the paper's
};

struct SynthRequest {
    std::string library;  // names the library in messages
    // The target: a song to hear, or (without one) a silent grid of `beats` beats at `bpm`.
    std::string audio;
    double bpm = 0.0;
    std::size_t beats = 0;
    double first_beat_s = 0.0;
    int meter = 4;
    double offset_s = 0.0;  // audio time of the output's frame 0
    SynthOrder order = SynthOrder::Match;
    std::uint64_t seed = 1;  // of SynthOrder::Random
    fusion::LibraryParams library_params;
    fusion::PlannerParams planner;
    fusion::RenderParams render;
    // Receives each warning as it arises (the result keeps them too).
    std::function<void(const std::string&)> on_warning;
};

struct SynthResult {
    fusion::PrimitiveLibrary library;
    MusicGrid target;         // the grid danced to
    std::string target_name;  // the song, or "--bpm N --beats K"
    std::vector<fusion::Slot> slots;
    fusion::SynthPlan plan;
    fusion::RenderedDance dance;
    fusion::SynthQuality quality;
    std::vector<std::string> warnings;
};

// Throws UsageError for a target that is neither a song nor a whole silent grid: callers
// check before reading a library.
void check_synth_target(const SynthRequest& request);

// Throws UsageError (check_synth_target) and InputError naming the song or the library for
// a song without beats, no beats after the offset, or primitives too long for the target.
SynthResult synthesize(const SynthRequest& request, std::vector<fusion::LibraryDance> dances);

}  // namespace choreoseg::pipeline

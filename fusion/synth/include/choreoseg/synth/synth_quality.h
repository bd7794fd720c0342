// SPDX-License-Identifier: GPL-3.0-or-later
// The measured quality of a composed dance: beat alignment with the song, the largest joint
// jump at a join against ordinary frame-to-frame motion, foot sliding, what the joins cost.
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/synth/primitive_library.h"
#include "choreoseg/synth/synth_planner.h"
#include "choreoseg/synth/synth_render.h"
#include "choreoseg/motion/motion_quality.h"

namespace choreoseg::fusion {

struct QualityParams {
    motion::BeatAlignmentParams beat_alignment;
    // A join's jump is the largest joint step within this many frames of the join: a
    // teleport shows in the step that crosses it, one frame of slack for rounding.
    std::size_t join_half_window_frames = 1;
};

struct SynthQuality {
    double beat_alignment = 0.0;  // AIST++ score over the danced span, 0..1
    std::size_t motion_beats = 0;
    std::vector<double> motion_beats_s;  // audio time of the output's kinematic beats
    std::size_t music_beats = 0;
    double median_frame_motion = 0.0;  // source units per frame (the largest joint step, median over steps)
    // At each join, the largest joint step (motion included) and the largest joint jump (the
    // step's excess over its neighbours' trend: what is not motion), source units.
    std::vector<double> join_steps, join_jumps;
    double max_join_step = 0.0, max_join_jump = 0.0;
    double max_join_step_ratio = 0.0;  // max_join_step / median_frame_motion
    double max_join_jump_ratio = 0.0;  // max_join_jump / median_frame_motion
    double foot_sliding_per_s = 0.0;   // source units per second, planted feet along the floor
    double foot_sliding_h_per_s = 0.0;  // the same in body heights per second
    double library_foot_sliding_h_per_s = 0.0;  // the takes' own, over the contacts the pieces use
    double mean_join_cost = 0.0;        // transition cost (no repeat penalty), body heights
    double mean_join_pose_h = 0.0;
    std::size_t repeats = 0;
    std::size_t continuations = 0;  // joins that replay a take's own order  // joins into a primitive used within the repeat window
};

SynthQuality measure_synth(const PrimitiveLibrary& lib, const SynthPlan& plan, const RenderedDance& dance,
                           const audio::BeatGrid& target, const QualityParams& params = {});

}  // namespace choreoseg::fusion

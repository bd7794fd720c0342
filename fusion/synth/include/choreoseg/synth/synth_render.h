// SPDX-License-Identifier: GPL-3.0-or-later
// Turning a plan into motion: each primitive retimed beat by beat onto the song's beats,
// resampled at the output frame rate, moved so it starts where and facing the way the
// previous one ended, and blended into it across the join.
#pragma once

#include <optional>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/synth/primitive_library.h"
#include "choreoseg/synth/synth_planner.h"
#include "choreoseg/synth/synth_slots.h"
#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/candidates.h"

namespace choreoseg::fusion {

struct RenderParams {
    // Length of the slerp blend centred on each join, in beats of the song: half a beat is
    // long enough to hide a pose difference of a few centimetres per frame and short enough
    // that the primitive's first accent (on its first beat) is already its own motion.
    double join_blend_beats = 0.5;
    // Audio time the dance lasts until (the end of the song's last slot), the last pose held
    // after the last piece: a held slot at the end is still danced (standing), so the dance
    // is as long as the song's beats. Unset: the dance stops with its last piece.
    std::optional<double> hold_until_s;
};

struct RenderedDance {
    motion::BvhDocument bvh;  // the first take's skeleton, at the library's frame rate
    double start_s = 0.0;     // audio time of frame 0
    double dance_start_s = 0.0, dance_end_s = 0.0;  // audio time of the first piece's start, the last one's end
    std::vector<double> join_times_s;               // audio time of each join (pieces[i + 1] start)
    std::vector<double> join_blend_s;               // the blend length used at each join
    std::vector<motion::ContactInterval> contacts;  // the takes' foot contacts, on output frames
};

// Frames from audio time start_s to the end of the last piece (or params.hold_until_s, when
// later), holding the first pose before
// the first piece and the previous piece's last pose through held slots.
// Throws std::invalid_argument for a plan without pieces.
RenderedDance render_plan(const PrimitiveLibrary& lib, const SynthPlan& plan, const audio::BeatGrid& target,
                          double start_s, const RenderParams& params = {});

}  // namespace choreoseg::fusion

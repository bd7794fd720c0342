// SPDX-License-Identifier: GPL-3.0-or-later
#include "offset_decision.h"

#include <vector>

#include "choreoseg/pipeline/pipeline_error.h"
#include "warning_text.h"

namespace choreoseg::pipeline {

namespace {

// The estimate replaces the given offset only when the beats line up this far above chance
// at the best offset (confidence; the generated sample scores 1.0, Dance with Melody's
// cha-cha against its mp3 0.48) and the best beats every alignment at least half a beat away
// by this share of its score (whole_beat_margin): a shift by whole 8-counts that still fits
// the music scores within a few percent of the truth (the sample: 9%), so the margin only
// has to rule out a tie.
constexpr double kMinOffsetConfidence = 0.6;
constexpr double kMinWholeBeatMargin = 0.05;

// Motion events that should fall on beats: weight-effort minima and footfalls (mocap time).
std::vector<double> motion_events_s(const motion::MotionCandidates& mc) {
    std::vector<double> t;
    for (const auto& b : mc.motion_beats) t.push_back(static_cast<double>(b.frame) / mc.fps);
    for (const auto& f : mc.footsteps) t.push_back(static_cast<double>(f.frame) / mc.fps);
    return t;
}

// The shortest way to print a bar in a warning: 0.6, 0.05.
std::string bar_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

OffsetDecision decide_offset_on_heard_grid(const MusicGrid& heard, const MusicGrid& dancer,
                                           const fusion::OffsetSearch& search, double& offset_s,
                                           const WarningSink& warn) {
    OffsetDecision d;
    d.basis = OffsetDecision::Basis::Beats;
    d.min_confidence = kMinOffsetConfidence;
    d.min_whole_beat_margin = kMinWholeBeatMargin;
    if (!dancer.grid.tempo) {
        warn("--auto-offset: no beat in the motion (" + dancer.motion->no_beat_reason + "); keeping the offset " +
             fixed_text(offset_s) + " s");
        return d;
    }
    const auto e = fusion::estimate_offset_from_grids(heard.grid, dancer.grid, search);
    d.estimate = e;
    d.accepted = e.confidence >= kMinOffsetConfidence && e.whole_beat_margin >= kMinWholeBeatMargin;
    if (d.accepted) {
        offset_s = e.offset_s;
    } else {
        warn("--auto-offset: the best offset " + fixed_text(e.offset_s) + " s (confidence " +
             fixed_text(e.confidence, 2) + ", runner-up " + fixed_text(e.runner_up_offset_s) +
             " s, whole-beat margin " + fixed_text(e.whole_beat_margin, 2) + ") is below confidence " +
             bar_text(kMinOffsetConfidence) + " or margin " + bar_text(kMinWholeBeatMargin) +
             "; keeping the offset " + fixed_text(offset_s) + " s");
    }
    return d;
}

OffsetDecision decide_offset_on_hand_grid(const MusicGrid& hand, const motion::MotionCandidates& candidates,
                                          const fusion::OffsetSearch& search, double& offset_s,
                                          const std::string& take_path) {
    const auto events = motion_events_s(candidates);
    if (events.empty()) throw InputError(take_path + ": no motion beats or footsteps to align with the grid");
    OffsetDecision d;
    d.basis = OffsetDecision::Basis::Events;
    d.estimate = fusion::estimate_offset(hand.grid.beats, events, search);
    d.accepted = true;
    offset_s = d.estimate->offset_s;
    return d;
}

}  // namespace choreoseg::pipeline

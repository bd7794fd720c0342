// SPDX-License-Identifier: GPL-3.0-or-later
// Every tunable of the segmentation methods, each a named default with its unit and reason.
#pragma once

#include <string>

#include "choreoseg/fusion/boundary_model.h"
#include "choreoseg/motion/repetition.h"

namespace choreoseg::fusion {

struct SegmentParams {
    // Half-width of the region around a candidate in which a beat pulls it in. The paper's
    // "one half of the musical tempo" read as a region half a beat wide: a +-0.5 beat
    // window would always contain a beat and could never drop a candidate.
    double snap_window_beats = 0.25;

    // Two consecutive footstep intervals count as "the same length" when they differ by at
    // most this much; a quarter beat tells a step on the beat from one on the off-beat.
    double footstep_interval_tolerance_beats = 0.25;

    // A stretch of equal footstep intervals must hold at least this many intervals before it
    // is one primitive ("the interval has the same length as the next interval": two).
    int footstep_min_equal_intervals = 2;

    // A footstep candidate is a landing (paper 4.3), so a stretch's first step began one
    // interval earlier: the primitive ("the area around these footsteps") starts there, and
    // that start is a footstep boundary. Off: the stretch starts at its first landing.
    bool footstep_stretch_includes_first_step = true;

    // Our addition (paper 5.1 error analysis): segments one count long are almost never
    // real, so of two boundaries closer than this the better supported one stays. 0 = off.
    double min_segment_beats = 2.0;

    // Our addition: symmetry and footstep candidates closer than this to an 8-count start
    // are the 8-count boundary seen by another cue and merge into it. 0 = off.
    double merge_window_beats = 0.0;

    // Our addition: candidates within one beat of a downbeat move onto it, since primitives
    // start on bar lines (Dance-with-Melody units all do; chosen on that data and the sample
    // together, see docs/segmentation-accuracy.md). 0 = off.
    double downbeat_window_beats = 1.0;

    // Our addition: after the rules, footstep boundaries that found no beat (nor a downbeat
    // within downbeat_window_beats) are dropped, so every segment is a whole number of beats.
    // The paper keeps them ("we use the frame as it is"); dropping them scored better on the
    // sample and Dance with Melody together. They still shape the footstep stretches.
    bool drop_unsnapped_footsteps = true;

    // Our addition: a boundary that is not an 8-count needs this many distinct cues (symmetry,
    // footstep) agreeing on its beat. 1 = any cue (the paper).
    int min_cues = 1;

    // Our addition: a boundary off the bar lines (neither an 8-count nor a downbeat) needs
    // this many distinct cues agreeing on its beat. 1 = any cue (the paper).
    int off_bar_min_cues = 1;

    // Our addition: the repetition cue (motion/repetition.h). A bar line that is not an
    // 8-count becomes a boundary where a repeated stretch of the dance starts or ends with at
    // least this change (0-1). Above 1 = off. Of 0.25-0.4, tried on the sample and Dance with
    // Melody together, 0.35 scored best and every other value within 0.03 of it
    // (docs/segmentation-accuracy.md).
    double repetition_threshold = 0.35;

    // Our addition: a symmetry or footstep boundary off the 8-counts stands only where the
    // repetition change at its beat reaches repetition_threshold too. On Dance with Melody the
    // footstep cue fires on nearly every bar line and on many off-beats (cha-cha's "4-and-1"),
    // and only the repetition structure tells the figure boundaries among them.
    bool repetition_gates_cues = true;

    motion::RepetitionParams repetition;

    // `okada` decides each candidate boundary with a fitted model (boundary_model.h) that weighs
    // the cues, the repetition change, pose and speed change, the position in the 8-count and
    // the phrase, and the beats since the previous boundary. Off: the hand-set rules above
    // (min_cues, off_bar_min_cues, repetition_threshold, repetition_gates_cues) decide instead.
    bool learned_decision = true;

    // The learned decision's trade of precision for recall: a boundary needs at least this
    // probability. Below 0: the model's own threshold (chosen by nested leave-one-dance-out).
    double min_confidence = -1.0;

    // The learned decision: when above 0, the threshold is set so that this many boundaries
    // come out (as near as the probabilities allow), instead of min_confidence.
    int boundaries = 0;

    // The learned decision's weights: the shipped ones unless a model file replaces them.
    BoundaryModel boundary_model = default_boundary_model();
};

// The paper's rules exactly, without our additions (`--method okada-paper`).
SegmentParams paper_params(SegmentParams p);

}  // namespace choreoseg::fusion

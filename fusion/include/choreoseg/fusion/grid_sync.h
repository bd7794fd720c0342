// SPDX-License-Identifier: GPL-3.0-or-later
// Does the dancer follow the soundtrack? The beat grid seen in the motion against the one heard
// in the music: tempo ratio, how many beats land together at the best offset, and how far the
// two drift apart over the take. Takes that were resampled to a fixed number of frames per beat
// (Dance with Melody) or danced to another count keep a steady motion grid that the heard beats
// do not follow; segmenting them on the heard grid puts every boundary in the wrong place.
#pragma once

#include <string>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/offset_estimation.h"

namespace choreoseg::fusion {

struct SyncParams {
    // The two tempi agree when their ratio is within this of 1, 2 or 1/2 (a dancer may move in
    // half or double time): the tolerance `beats --check-bpm` uses.
    double tempo_tolerance = 0.02;
    // A beat of the slower grid is "on" the other when it lies within this many beats of one of
    // its beats: 0.15 beat is about the +-70 ms of beat-tracking F at 120 BPM.
    double on_beat_tolerance_beats = 0.15;
    // The dancer follows the music when at least this share of the beats are on ...
    double min_on_beat_fraction = 0.8;
    // ... and the median deviation of consecutive windows of drift_window_beats beats spreads by
    // at most max_drift_beats: a quarter beat between the best and the worst window is an
    // eighth note off somewhere in the take, which a dancer on the music never is (the sample:
    // 0.01; Dance with Melody's cha-cha against its mp3: 0.45).
    double drift_window_beats = 16.0;
    double max_drift_beats = 0.25;
};

struct GridSync {
    double motion_bpm = 0.0;  // 0: no beat in the motion
    double audio_bpm = 0.0;   // 0: none heard
    double ratio = 0.0;       // motion_bpm / audio_bpm (0 when either is missing)
    double offset_s = 0.0;    // audio time of mocap frame 0 that best lays the grids together
    double confidence = 0.0;  // of that offset: the beat alignment's (estimate_offset_from_grids)
    double on_beat_fraction = 0.0;  // at offset_s
    double drift_beats = 0.0;       // largest minus smallest window deviation, in beats
    bool follows_audio = false;
    std::string reason;             // why not, in a few words ("" when it follows)
};

// heard: audio time; motion: mocap time. The offset is searched as `search` says (centred on
// the offset the caller believes). Never throws: a grid without beats gives follows_audio false.
GridSync compare_grids(const audio::BeatGrid& heard, const audio::BeatGrid& motion, const OffsetSearch& search,
                       const SyncParams& params = {});

}  // namespace choreoseg::fusion

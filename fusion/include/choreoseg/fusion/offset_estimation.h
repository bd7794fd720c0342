// SPDX-License-Identifier: GPL-3.0-or-later
// Aligning the two clocks: the audio time of mocap frame 0, from motion beats vs audio beats.
#pragma once

#include <vector>

namespace choreoseg::fusion {

struct OffsetSearch {
    double center_s = 0.0;  // search around this offset
    double range_s = 30.0;  // +- this much (issue 5 default)
    // Scan step; 5 ms is a fifth of a 40 fps frame, far below any beat-phase error that matters.
    double step_s = 0.005;
    // Width (standard deviation, in beats) of the kernel that scores how close a motion event
    // lies to a beat: a tenth of a beat tolerates mocap jitter of a frame or two.
    double kernel_beats = 0.1;
};

struct OffsetEstimate {
    double offset_s = 0.0;
    // How far the best alignment rises above chance (0: no better than random phase, 1: every
    // motion event exactly on a beat).
    double confidence = 0.0;
    double score = 0.0;  // mean kernel value of the motion events at offset_s
    // Best alignment at least half a beat away from offset_s, and its score: beats repeat, so a
    // score close to `score` there means the whole-beat phase is ambiguous.
    double runner_up_offset_s = 0.0;
    double runner_up_score = 0.0;
};

// motion_events_s are mocap times (weight-effort minima, footfalls); audio_beats_s audio time,
// strictly increasing. Events that an offset pushes outside the beats score nothing there, so
// the take has to fit inside the music. Throws std::invalid_argument with fewer than two beats
// or no motion events.
OffsetEstimate estimate_offset(const std::vector<double>& audio_beats_s, const std::vector<double>& motion_events_s,
                               const OffsetSearch& search = {});

}  // namespace choreoseg::fusion

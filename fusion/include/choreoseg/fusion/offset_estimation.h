// SPDX-License-Identifier: GPL-3.0-or-later
// Aligning the two clocks: the audio time of mocap frame 0, from motion beats vs audio beats.
#pragma once

#include <vector>

#include "choreoseg/core/beat_grid.h"

namespace choreoseg::fusion {

struct OffsetSearch {
    double center_s = 0.0;  // search around this offset
    double range_s = 30.0;  // +- this much: a take rarely starts later than that
    // Scan step; 5 ms is a fifth of a 40 fps frame. The best step is then refined between its
    // neighbours (a parabola through the three scores), so the offset is not quantised to it.
    double step_s = 0.005;
    // Width (standard deviation, in beats) of the kernel that scores how close a motion event
    // lies to a beat: a tenth of a beat tolerates mocap jitter of a frame or two.
    double kernel_beats = 0.1;
    // With activity envelopes: how much their correlation weighs against the beat phase. Beats
    // repeat, so phase alone cannot tell whole-beat shifts apart; when the music and the dancer
    // start, stop, swell and rest together, the envelopes can.
    double envelope_weight = 1.0;
    // Envelopes are compared at this rate, averaged over its bins: 20 Hz keeps a beat's detail
    // at up to 300 bpm and makes the whole-range scan cheap.
    double envelope_rate_hz = 20.0;
};

// How active something is over time: audio onset novelty, or the dancer's weight effort.
// Sample k is at start_s + k / rate_hz on its own clock (audio or mocap).
struct ActivityEnvelope {
    std::vector<double> values;
    double rate_hz = 0.0;
    double start_s = 0.0;
};

struct OffsetEstimate {
    double offset_s = 0.0;
    // How far the beat phase at offset_s rises above chance (0: no better than random phase,
    // 1: every motion event exactly on a beat).
    double confidence = 0.0;
    double score = 0.0;  // mean kernel value of the motion events at offset_s (envelope-weighted)
    // Best alignment at least half a beat away from offset_s, and its score: beats repeat, so a
    // score close to `score` there means the whole-beat phase is ambiguous.
    double runner_up_offset_s = 0.0;
    double runner_up_score = 0.0;
    // (score - runner_up_score) / score, in [0, 1]: how clearly the best alignment beats every
    // other one at least half a beat away. Near 0 the whole-beat shift is a guess even when
    // `confidence` (beat phase only) is high: motion events repeat with the beat, so only the
    // activity envelopes can tell whole beats apart, and on time-normalised takes (Dance with
    // Melody) they cannot.
    double whole_beat_margin = 0.0;
};

// motion_events_s are mocap times (weight-effort minima, footfalls); audio_beats_s audio time,
// strictly increasing. Events that an offset pushes outside the beats score nothing there, so
// the take has to fit inside the music. Throws std::invalid_argument with fewer than two beats
// or no motion events.
// With both envelopes given, each offset's phase score is weighted by (1 + envelope_weight *
// max(0, r)), r the correlation of the two envelopes at that offset.
OffsetEstimate estimate_offset(const std::vector<double>& audio_beats_s,
                               const std::vector<double>& motion_events_s,
                               const OffsetSearch& search = {},
                               const ActivityEnvelope* audio_activity = nullptr,
                               const ActivityEnvelope* motion_activity = nullptr);

// Beats against beats: the offset that lays the dancer's beat grid (motion/motion_beat_grid.h,
// mocap time) on the heard one (audio time). Each offset scores the mean kernel value of the
// motion beats against the heard beats, plus eight_count_weight times that of the motion's
// 8-count starts against the heard 8-count starts (kernel narrowed to the same width in beats):
// beats repeat, so only the 8-counts tell whole-beat shifts apart. `confidence` is the beat
// phase's rise above chance as in estimate_offset; `whole_beat_margin` how clearly the best
// beats the runner-up at least half a beat away. Throws std::invalid_argument with fewer than
// two heard beats or no motion beats.
struct GridAlignmentWeights {
    // The 8-count term weighs half the beat term: it only has to break the whole-beat tie, and a
    // heard 8-count phase is wrong more often than a heard beat.
    double eight_count_weight = 0.5;
};
OffsetEstimate estimate_offset_from_grids(const audio::BeatGrid& heard, const audio::BeatGrid& motion,
                                          const OffsetSearch& search = {}, const GridAlignmentWeights& weights = {});

// Correlation (Pearson, over the overlap) of the motion envelope shifted by offset_s against
// the audio envelope, both resampled to rate_hz; 0 when they overlap by less than half the take.
double envelope_correlation(const ActivityEnvelope& audio, const ActivityEnvelope& motion,
                            double offset_s, double rate_hz = 20.0);

}  // namespace choreoseg::fusion

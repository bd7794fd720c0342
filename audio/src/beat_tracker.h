// SPDX-License-Identifier: GPL-3.0-or-later
// Offline global beat tracking: dynamic programming over the whole novelty curve with a
// per-frame target period (so drift and tempo changes are followed), then an anti-phase
// check against the kick band and trimming of beats in silence.
#pragma once

#include <vector>

#include "onset_features.h"

namespace choreoseg::audio {

struct BeatTrackerParams {
    double tightness = 150.0;         // on log(interval/period)^2: 5% off costs ~0.4 mean onsets
    double min_interval_ratio = 0.5;  // earliest predecessor, in periods
    double max_interval_ratio = 2.0;  // latest predecessor, in periods
    double antiphase_margin = 1.25;   // off-beat kick evidence must beat on-beat by this to shift
    int kick_search_frames = 3;       // +-30 ms around a beat when reading kick onsets
    double silence_db = -50.0;        // frame energy this far below the loudest frame is silence
    double end_onset_ratio = 0.25;    // end beats need an onset >= this x the median beat's
};

// Beat frames (fractional frames are not used: 10 ms resolution) of the novelty.
// `period` holds the target beat period in frames for every frame.
std::vector<double> track_beats(const std::vector<float>& novelty,
                                const std::vector<double>& period, const OnsetFeatures& features,
                                const BeatTrackerParams& p = {});

// Midpoints between consecutive beats: the grid half a beat later.
std::vector<double> shift_to_offbeats(const std::vector<double>& beats);

}  // namespace choreoseg::audio

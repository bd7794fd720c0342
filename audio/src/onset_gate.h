// SPDX-License-Identifier: GPL-3.0-or-later
// Is there anything to beat-track? Two statistics of the raw spectral flux tell real music,
// however soft its onsets, from the sounds that have no beat: a held sound (tone, chord,
// drone) changes too little, stationary noise changes evenly, music changes in onsets.
#pragma once

#include "onset_features.h"

namespace choreoseg::audio {

struct OnsetGateParams {
    // Frames more than this far below the loudest frame are silence, not part of the sound
    // judged (the beat tracker's own silence floor).
    double silence_db = -50.0;
    double high_percentile = 95.0;  // "an onset frame" for the peakiness ratio
};

struct OnsetGateStats {
    // 95th percentile over audible frames of the summed log-magnitude increase (nepers over
    // all bins): the onsets' flux. A held chord with a slow swell reaches 0.95, a tone 0.03;
    // the softest dev clip 2.45. (The median fails here: a clean drum loop's is ~0.)
    double onset_flux = 0;
    // That 95th percentile over the median: stationary noise ~1.25, the dev clips 1.65 and
    // up; capped at kMaxPeakiness where the median is ~0 (sparse onsets in silence).
    double flux_peakiness = 0;
};

inline constexpr double kMaxPeakiness = 1000.0;

OnsetGateStats onset_gate_stats(const OnsetFeatures& f, const OnsetGateParams& p = {});

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// One onset-strength curve from the band features: what the tempo and beat stages read.
#pragma once

#include <vector>

#include "onset_features.h"

namespace choreoseg::audio {

struct NoveltyParams {
    // Weight of the linear kick-band onset against the summed log-flux bands (each band
    // normalised to mean 1). 0: linear energy is so peaky that half-note kick patterns took
    // over the autocorrelation (3 GTZAN clips lost their tempo at 2). The kick band decides
    // beat phase and downbeats instead (beat_tracker, bar_analyzer).
    double low_onset_weight = 0.0;
    double detrend_window_s =
        1.0;  // local mean removed over this span: loudness swells are not onsets
    int low_onset_lag_frames = 3;  // kick energy rises over ~30 ms
    int edge_frames = 4;           // half a 64 ms frame + the flux lag: padding, not music
    // Gaussian smoothing (standard deviation) of the summed flux before detrending: a soft
    // onset spreads its flux over several frames, and the autocorrelation of the smoothed
    // curve keeps its period where the raw one is mostly frame noise. 0: none.
    double smooth_sd_s = 0.02;
};

// Rectified, detrended onset strength per frame, mean ~1 where there is music.
std::vector<float> combine_novelty(const OnsetFeatures& f, const NoveltyParams& p = {});

// Rise of linear low-band (kick) energy per frame, normalised to mean 1.
std::vector<float> low_band_onset(const OnsetFeatures& f, int lag_frames);

// x minus its centred moving average over `window` frames, negatives set to zero.
std::vector<float> detrend_rectify(const std::vector<float>& x, int window);

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// The onset features of a steady, loud, featureless sound, for tests of the stages that read
// features beside a novelty curve or a beat list (tracker, grid decoder, bar phase).
#pragma once

#include <cstddef>

#include "onset_features.h"

namespace choreoseg::test {

// Energy in every frame (audible, so nothing is dropped as silence), no flux, no bass, no
// chroma: no cue of its own for the anti-phase check or the bar decision.
inline audio::OnsetFeatures flat_onset_features(std::size_t frames, double frame_rate_hz) {
    audio::OnsetFeatures f;
    f.frame_rate_hz = frame_rate_hz;
    f.band_flux.assign(frames * audio::kBands, 0.0f);
    f.low_energy.assign(frames, 0.0f);
    f.frame_energy.assign(frames, 0.01f);
    f.chroma.assign(frames * 12, 0.0f);
    return f;
}

}  // namespace choreoseg::test

// SPDX-License-Identifier: GPL-3.0-or-later
// Bar level: meter (3 or 4), downbeat phase and which downbeat starts each 8-count,
// from per-beat cues (kick onsets, harmonic change, accent, loudness change).
#pragma once

#include <optional>
#include <vector>

#include "onset_features.h"

namespace choreoseg::audio {

struct BarParams {
    double kick_weight = 1.0;           // low-band onsets mark bar starts in most dance music
    double harmony_weight = 1.5;        // chords change on the bar line: the strongest single cue
    double accent_weight = 0.5;         // overall onset strength: weak alone, helps break ties
    double triple_margin = 0.3;         // 3/4 must win by this (z units): 4/4 is far more common
    double phrase_harmony_weight = 1.0; // two-bar harmonic change at an 8-count start
    double phrase_energy_weight = 1.0;  // loudness step at an 8-count start (sections begin on 1)
    double phrase_accent_weight = 1.0;  // crash / accent on the downbeat that starts a phrase
    int search_frames = 3;              // +-30 ms window around a beat for onset cues
};

struct BarResult {
    int meter = 4;
    std::size_t first_downbeat = 0;  // beat index
    std::size_t eight_count_phase = 0;  // 0 or 1 among the downbeats
};

// beats: beat frames. meter / first_downbeat_beat: overrides when given.
BarResult analyse_bars(const std::vector<double>& beats, const OnsetFeatures& f,
                       const std::vector<float>& novelty, std::optional<int> meter,
                       std::optional<std::size_t> first_downbeat_beat, const BarParams& p = {});

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// Bar level: meter (3 or 4), downbeat phase and which downbeat starts each 8-count,
// from per-beat cues (kick onsets, harmonic change, accent, loudness change).
#pragma once

#include <optional>
#include <vector>

#include "bar_phase_model.h"
#include "choreoseg/audio/analyze.h"
#include "onset_features.h"

namespace choreoseg::audio {

struct BarParams {
    // Weights chosen on the whole dev set (GTZAN + synthetic), see docs/beat-accuracy.md.
    double kick_weight = 2.0;     // kick onsets mark bar starts: the best single cue on the dev set
    double harmony_weight = 1.0;  // chords change on the bar line
    double accent_weight = 0.5;
    // Kick onsets cannot tell beat 1 from beat 3 when kicks fall on both (their 1-vs-3 contrast
    // had the right sign on 6 of 11 GTZAN clips); the bass chord change (1.95 Hz bins) on 10,
    // the 11th a tie. So the bass picks between the winning phase and the one half a bar away.
    bool bass_decides_half_bar = true;
    double bass_min_gap_z = 0.0;  // the half-bar alternative must beat the bass contrast by this
    // Quiet-beat / loud-beat bass energy (power ratio, -20 dB) below which the low band is only
    // kick tails (drum-only test piece: 0.0000; GTZAN clips 0.0004-0.71, synthetic >= 0.07).
    double bass_sustain_min_ratio = 0.01;
    double triple_margin = 0.3;  // 3/4 must win by this (z units): 4/4 is far more common
    double phrase_harmony_weight =
        0.5;  // two-bar harmonic change at an 8-count start (weak on the dev set)
    double phrase_energy_weight = 0.5;  // loudness step at an 8-count start (sections begin on 1)
    double phrase_accent_weight = 1.0;  // crash (bright onset) on the downbeat that starts a phrase
    double phrase_fill_weight = 1.0;    // drum fill in the beat that leads into a phrase
    int search_frames = 3;              // +-30 ms window around a beat for onset cues
    // Weight of the learned downbeat activation's contrast (a cue beside kick, harmony and
    // accent) when analyse_bars is given one; chosen by cross-validation
    // (--downbeat-net-weight, docs/beat-accuracy.md).
    double learned_downbeat_weight = 0.0;
    // The learned bar-phase choice (bar_phase_model.h): when given, its score over the
    // candidates decides meter and phase instead of the weights above and the bass step.
    const BarPhaseModel* model = nullptr;
};

struct BarResult {
    int meter = 4;
    std::size_t first_downbeat = 0;     // beat index
    std::size_t eight_count_phase = 0;  // 0 or 1 among the downbeats
    // Every (meter, phase) the decision weighed, with its features (kBarFeatureNames).
    std::vector<BarCandidate> candidates;
};

// beats: beat frames. meter / first_downbeat_beat: overrides when given. learned_downbeat:
// a learned downbeat activation at the onset frames (optional).
BarResult analyse_bars(const std::vector<double>& beats, const OnsetFeatures& f,
                       const std::vector<float>& novelty, std::optional<int> meter,
                       std::optional<std::size_t> first_downbeat_beat, const BarParams& p = {},
                       const std::vector<float>* learned_downbeat = nullptr);

}  // namespace choreoseg::audio

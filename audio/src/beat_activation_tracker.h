// SPDX-License-Identifier: GPL-3.0-or-later
// `--tracker net`: the beat grid from the learned activations. Tempo, local period and beat
// positions come from the DSP decoder (TempoEstimator, track_beats) reading the beat
// activation as its novelty; the bars from the DSP bar analyser on those beats.
#pragma once

#include <optional>
#include <vector>

#include "beat_activation.h"
#include "choreoseg/audio/analyze.h"
#include "onset_features.h"

namespace choreoseg::audio {

struct ActivationTrackerParams {
    // track_beats' tightness was tuned on a novelty of mean ~1, so the activation is scaled
    // to that mean before decoding.
    double novelty_mean = 1.0;
    // The network is trained on annotated beat frames, so its peaks need no lead correction
    // (the DSP path's +7 ms compensates its 64 ms flux window).
    double beat_offset_s = 0.0;
    // Bar phase from the network's downbeat output instead of the DSP bar analyser. Off: on
    // the fold-0 GTZAN clips (out of fold) the output gave downbeat F 0.30 genre-balanced,
    // the bar analyser on the same network beats 0.54 (docs/beat-activation.md).
    bool downbeats_from_network = false;
    // A 3/4 reading needs this much more downbeat contrast (mean activation on the chosen
    // beats minus the others) than the best 4/4 phase: 4/4 is far more common.
    double triple_margin = 0.05;
    // The anti-phase kick check of the DSP tracker is off: the network already saw the kicks.
    double antiphase_margin = 1e9;
    // Below this peak beat activation anywhere there is no beat (noise, a held chord).
    float min_peak_activation = 0.2f;
    // The DSP tempo estimator weighs "the beat splits in two, not three" from peaks at T/2
    // in the onset novelty; the activation has peaks on beats only, so that evidence is
    // noise there (it moved GTZAN blues.00005 from 68 to 103 BPM, a 3:2 error). Off.
    double subdivision_weight = 0.0;
    // The DSP's no-periodicity floor (0.12) gave 18% of the fold-0 GTZAN clips no beat
    // (jazz.00010: 0.113 at the right tempo): the activation is near zero between beats, so
    // swing and rubato lower its autocorrelation more than the onset novelty's. The peak
    // activation (min_peak_activation) already rejects noise and held sounds.
    double min_periodicity = 0.05;
    // Mean-square frame energy below this everywhere is digital silence (-70 dBFS), as DSP.
    double silence_mean_square = 1e-7;
    double hold_bpm_pct = 4.0;  // --bpm holds the tempo within this percentage, as DSP
};

// Bar phase from the downbeat activation: the meter (opts.meter or 3/4) and the index of the
// first downbeat whose beats carry the most downbeat activation over the rest.
struct DownbeatChoice {
    int meter = 4;
    std::size_t first_downbeat = 0;
};
DownbeatChoice choose_downbeats(const std::vector<double>& beat_frames,
                                const std::vector<float>& downbeat_activation,
                                std::optional<int> meter, const ActivationTrackerParams& p = {});

// Fills a.grid (and a.novelty with the beat activation) from the activations; warnings for
// "no beat" as the DSP path words them. `f` supplies silence trimming and 8-count cues.
void analyse_activations(AudioAnalysis& a, const BeatActivations& act, const OnsetFeatures& f,
                         const AnalysisOptions& opts, const ActivationTrackerParams& p = {});

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// The decoder: a frame-wise beat activation in, a beat grid out (no-beat gate, tempo,
// dynamic-programming beats, bars). Any activation can feed it: the onset novelty of
// novelty.h today, a learned beat activation tomorrow.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "onset_features.h"
#include "tempo.h"

namespace choreoseg::audio {

struct GridDecoderParams {
    // --bpm: the global tempo is searched within this percentage of the given value (the
    // median beat interval must stay within 2% of it) ...
    double hold_global_pct = 1.5;
    // ... and the local tempo may drift this far from the given value, following the music.
    double hold_local_pct = 1.0;
    // ... and every beat interval stays within this of the local period, rounded inwards to
    // whole frames (at least the frames either side of the period): the onsets may not pull
    // the beats to another tempo. With the free tracker's 0.5-2 period window, 38 of 364 dev
    // clips ended 2-9% off the given tempo (docs/beat-accuracy.md).
    double held_interval_tolerance_pct = 2.0;
    // Log flux rises as soon as an onset enters the 64 ms window, so novelty peaks lead the
    // onset; measured on the synthetic corpus (exact truth): -7 ms. See docs/beat-accuracy.md.
    double beat_offset_s = 0.007;
    // The learned activation is trained on the annotated beat frames: its peaks need no
    // lead correction, so a mixed curve's offset is beat_offset_s times the novelty's share.
    double learned_beat_offset_s = 0.0;
};

struct DecodedGrid {
    BeatGrid grid;                      // empty, tempo nullopt: no beat
    BeatEvidence evidence;              // what the no-beat gate judged
    std::vector<TempoLevel> tempo_levels;  // the level model's candidates (free listening)
    std::vector<std::string> warnings;  // without the file name; the caller prefixes it
    std::vector<BarCandidate> bar_candidates;  // the bar readings weighed (bar_analyzer.h)
};

// The low- and high-band onset curves the tempo-level features read (tempo_candidates.h).
TempoBands tempo_bands(const OnsetFeatures& f);

// `activation`: beat strength per frame at features.frame_rate_hz (frame k centred at
// k / frame_rate_hz s), non-negative, mean about 1 where there is music. `features` supply
// the kick band, chroma and energy that the phase check and the bar analyser read.
// `learned_beat` (optional, same frames): a learned beat activation; the beat dynamic
// programme then reads opts.tunables.beat_net_weight of it (scaled to the activation's mean)
// and the rest of `activation`. Tempo, no-beat gate and local period read `activation`.
// `learned_downbeat` (optional): a learned downbeat activation, a bar-phase cue of weight
// opts.tunables.downbeat_net_weight.
DecodedGrid decode_grid(const std::vector<float>& activation, const OnsetFeatures& features,
                        const AnalysisOptions& opts, const GridDecoderParams& p = {},
                        const std::vector<float>* learned_beat = nullptr,
                        const std::vector<float>* learned_downbeat = nullptr);

// The curve the beat dynamic programme reads: (1 - w) * activation + w * learned, the learned
// one scaled to the activation's mean; `activation` itself when w is 0 or `learned` is
// empty or silent. Frames beyond the shorter curve take the activation alone.
std::vector<float> mix_beat_curve(const std::vector<float>& activation,
                                  const std::vector<float>& learned, double w);

}  // namespace choreoseg::audio

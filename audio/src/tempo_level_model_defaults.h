// SPDX-License-Identifier: GPL-3.0-or-later
// Written by tools/train/fit_tempo_level.py --header; do not edit by hand.
// The shipped weights of the tempo-level decision (tempo_level_model.h), dsp activation.
// Data: gtzan_dev (338) + gtzan_beats/audio16k (11) + the generated corpus (seed 1), every clip
// weighted by 1 / clips of its genre; candidates in 50-250 BPM; code at 5a26f33.
// L2 0.001, chosen by leave-one-fold-out over the five genre-stratified folds
// (docs/beat-accuracy.md).
// Acc1 of the choice, genre-balanced: out of fold 0.844, in fold 0.866, ceiling 0.968.
// Out of fold per genre: blues 0.82, classical 0.42, country 0.89, disco 0.82, hiphop
//  0.91, jazz 0.76, metal 1.00, pop 0.92, reggae 0.90, rock 1.00.
#pragma once

#include "tempo_candidates.h"

namespace choreoseg::audio::defaults {

inline constexpr const char* kTempoLevelModelName = "gtzan349+gen-dsp-l20.001";
// comb, acf_beat, acf_half, acf_third, acf_double, acf_triple, low_comb, high_comb, tempo_z, tempo_z2, onsets_per_beat_sq, beat_contrast, tempo_z_x_comb, tempo_z_x_low_comb, tempo_z_x_high_comb, tempo_z_x_beat_contrast
inline constexpr TempoFeatures kTempoLevelWeights{23.851349, 2.01871532, 0.776489989, -5.99628427, -0.447296588, -2.85216547, -5.37439145, -0.163921514, -2.56169579, -0.796969791, -1.19770769, -0.133374774, 3.85948649, 2.64594454, 1.14579502, -0.359186342};

}  // namespace choreoseg::audio::defaults

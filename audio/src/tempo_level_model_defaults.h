// SPDX-License-Identifier: GPL-3.0-or-later
// Written by tools/train/fit_tempo_level.py --header; do not edit by hand.
// The shipped weights of the tempo-level decision (tempo_level_model.h), dsp activation.
// Data: gtzan_dev (338) + gtzan_beats/audio16k (11) + the generated corpus (seed 1), every clip
// weighted by 1 / clips of its genre, candidates in 50-250 BPM; code at 98714a2. L2 0.003, chosen by leave-one-fold-out
// over the five genre-stratified folds (docs/beat-accuracy.md).
// Acc1 of the choice, genre-balanced: out of fold 0.823, in fold 0.841, ceiling 0.968.
// Out of fold per genre: blues 0.69, classical 0.45, country 1.00, disco 0.82, hiphop 1.00, jazz 0.70, metal 0.90, pop 0.77, reggae 0.90, rock 1.00.
#pragma once

#include "tempo_candidates.h"

namespace choreoseg::audio::defaults {

inline constexpr const char* kTempoLevelModelName = "gtzan349+gen-dsp-l20.003";
// comb, acf_beat, acf_half, acf_third, acf_double, acf_triple, low_comb, high_comb, tempo_z, tempo_z2, onsets_per_beat_sq, beat_contrast
inline constexpr TempoFeatures kTempoLevelWeights{15.7583796, 4.06008687, -1.83050247, -7.17641759, 0.342782904, -2.34897676, -3.69092649, -2.63876072, -1.876091, -1.01661913, -1.34787578, -0.0728254337};

}  // namespace choreoseg::audio::defaults

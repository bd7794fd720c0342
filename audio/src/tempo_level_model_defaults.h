// SPDX-License-Identifier: GPL-3.0-or-later
// Written by tools/train/fit_tempo_level.py --header; do not edit by hand.
// The shipped weights of the tempo-level decision (tempo_level_model.h), dsp activation.
// Data: gtzan_dev (338) + gtzan_beats/audio16k (11) + the generated corpus (seed 1), every clip
// weighted by 1 / clips of its genre; code at 30d4c2a. L2 0.01, chosen by leave-one-fold-out
// over the five genre-stratified folds (docs/beat-accuracy.md).
// Acc1 of the choice, genre-balanced: out of fold 0.796, in fold 0.835, ceiling 0.918.
// Out of fold per genre: blues 0.76, classical 0.44, country 1.00, disco 0.82, hiphop 1.00, jazz 0.65, metal 0.90, pop 0.77, reggae 0.80, rock 0.83.
#pragma once

#include "tempo_candidates.h"

namespace choreoseg::audio::defaults {

inline constexpr const char* kTempoLevelModelName = "gtzan349+gen-dsp-l20.01";
// comb, acf_beat, acf_half, acf_third, acf_double, acf_triple, low_comb, high_comb, tempo_z, tempo_z2, onsets_per_beat_sq, beat_contrast
inline constexpr TempoFeatures kTempoLevelWeights{8.68457076, 5.97818383, -2.71820113, -5.91045737, 1.14291435, -0.833218098, 1.03645491, -2.91197453, -1.1771666, -1.14951127, -0.95366502, -0.272486731};

}  // namespace choreoseg::audio::defaults

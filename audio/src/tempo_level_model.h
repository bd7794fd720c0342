// SPDX-License-Identifier: GPL-3.0-or-later
// The metrical-level (tempo octave, 3:2) decision: a conditional logit over a clip's tempo
// candidates, score = sum_i weight_i * feature_i (tempo_candidates.h), the highest score wins.
// Weights are fitted offline by tools/train/fit_tempo_level.py; the shipped ones are in
// tempo_level_model_defaults.h, another set may be read from a file (--tempo-model).
#pragma once

#include <string>

#include "tempo_candidates.h"

namespace choreoseg::audio {

class TempoLevelModel {
  public:
    // The weights compiled into the binary.
    static TempoLevelModel shipped();
    // File format (written by fit_tempo_level.py): a line "choreoseg-tempo-level 1", a line
    // "name NAME", then one line "FEATURE WEIGHT" per feature of kTempoFeatureNames, in any
    // order, each exactly once; '#' starts a comment. Throws DecodeError "PATH:LINE: problem".
    static TempoLevelModel from_file(const std::string& path);
    static TempoLevelModel from_text(const std::string& text, const std::string& name);

    double score(const TempoFeatures& x) const;
    const std::string& name() const { return name_; }
    const TempoFeatures& weights() const { return w_; }

  private:
    std::string name_;
    TempoFeatures w_{};
};

}  // namespace choreoseg::audio

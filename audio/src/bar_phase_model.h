// SPDX-License-Identifier: GPL-3.0-or-later
// The learned bar-phase choice: a conditional logit over a clip's bar candidates (meter 4 with
// its four phases, meter 3 with its three), score = sum_i weight_i * feature_i, the highest
// score wins. The features are the cues the bar analyser measures (bar_analyzer.h). Weights
// are fitted offline by tools/train/fit_bar_phase.py; the shipped ones
// (data/models/bar_phase_v1.txt) are compiled in, another set may be read from a file.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace choreoseg::audio {

enum class BarFeature {
    Kick,            // standardised contrast of the low-band onsets on the candidate's bar lines
    Harmony,         // ... of the chord change over one bar
    Accent,          // ... of the onset novelty
    BassChange,      // ... of the bass-chroma change over one bar (bass_change_sustained's raw form)
    BassChangeHeld,  // BassChange where the bass line is sustained (a bass line, not kicks), else 0
    LearnedDownbeat, // ... of the learned downbeat activation (0 when the network did not run)
    Triple,          // 1 for meter 3
    Count
};
inline constexpr std::size_t kBarFeatureCount = static_cast<std::size_t>(BarFeature::Count);
using BarFeatures = std::array<double, kBarFeatureCount>;
inline constexpr std::array<std::string_view, kBarFeatureCount> kBarFeatureNames = {
    "kick", "harmony", "accent", "bass_change", "bass_change_held", "learned_downbeat", "triple"};

class BarPhaseModel {
  public:
    // The weights compiled into the binary (data/models/bar_phase_v1.txt).
    static BarPhaseModel shipped();
    // File format (written by fit_bar_phase.py): a line "choreoseg-bar-phase 1", a line
    // "name NAME", then one line "FEATURE WEIGHT" per feature of kBarFeatureNames.
    // Throws DecodeError "PATH:LINE: problem".
    static BarPhaseModel from_file(const std::string& path);
    static BarPhaseModel from_text(const std::string& text, const std::string& name);

    double score(const BarFeatures& x) const;
    const std::string& name() const { return name_; }
    const BarFeatures& weights() const { return w_; }

  private:
    std::string name_;
    BarFeatures w_{};
};

}  // namespace choreoseg::audio

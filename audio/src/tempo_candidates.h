// SPDX-License-Identifier: GPL-3.0-or-later
// The metrical-level decision's evidence: for one tempo candidate (the periodicity peak or one
// of its x2, x1/2, x3/2, x2/3, x3, x1/3, x4/3, x3/4 relatives), what the audio says about it.
// The features are read by the tempo-level model (tempo_level_model.h), whose weights are
// fitted offline (tools/train/fit_tempo_level.py) on exactly these numbers.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "onset_features.h"

namespace choreoseg::audio {

// The order of the features in every weights file and in the training dump.
enum class TempoFeature : std::size_t {
    Comb,             // novelty autocorrelation averaged over the candidate's 4 first multiples
    AcfBeat,          // autocorrelation at the beat period T
    AcfHalf,          // at T/2: the beat splits in two
    AcfThird,         // at T/3: the beat splits in three
    AcfDouble,        // at 2T: a half bar
    AcfTriple,        // at 3T: a bar of three
    LowComb,          // comb of the 20-250 Hz flux (kick, bass)
    HighComb,         // comb of the 2-8 kHz flux (hi-hat, snare noise)
    TempoZ,           // log2(bpm / prior centre) / prior width: the learned log-tempo prior
    TempoZ2,          // its square
    OnsetsPerBeatSq,  // (log2 of novelty peaks per candidate beat)^2
    BeatContrast,     // log of on-beat over off-beat (half a beat later) novelty, phase folded
    // The log tempo times the evidence: how much a fast or slow candidate needs (a strong
    // comb at a slow tempo is a bar, at a fast one hi-hats).
    TempoZxComb,
    TempoZxLowComb,
    TempoZxHighComb,
    TempoZxBeatContrast,
    Count
};
inline constexpr std::size_t kTempoFeatureCount = static_cast<std::size_t>(TempoFeature::Count);
using TempoFeatures = std::array<double, kTempoFeatureCount>;

// Names as written in weights files and dumps, in TempoFeature order.
inline constexpr std::array<std::string_view, kTempoFeatureCount> kTempoFeatureNames = {
    "comb",      "acf_beat",  "acf_half", "acf_third",         "acf_double",   "acf_triple",
    "low_comb",  "high_comb", "tempo_z",  "tempo_z2",          "onsets_per_beat_sq", "beat_contrast",
    "tempo_z_x_comb", "tempo_z_x_low_comb", "tempo_z_x_high_comb", "tempo_z_x_beat_contrast"};

struct TempoCandidateParams {
    int comb_harmonics = 4;  // beat, half bar, 3 beats, bar: as the tempo search's comb
    // 20-250 Hz (bands 0-1) against 2-8 kHz (bands 5-6): kick and bass carry the beat,
    // hi-hats often its subdivision (beat-tracking notes).
    int low_first_band = 0, low_last_band = 1;
    int high_first_band = 5, high_last_band = 6;
    double detrend_window_s = 1.0;   // as the novelty: loudness swells are not onsets
    double peak_half_window_s = 0.05;  // a novelty peak is the maximum within +-50 ms
    double contrast_window_s = 8.0;  // the phase fold runs per window: drift blurs a longer one
    double contrast_hop_s = 4.0;
    double contrast_floor = 0.05;    // added to both sides of the ratio: silence is not infinite
    double min_onsets_per_s = 0.1;   // floor of the onset rate before its logarithm
};

// What the candidate features are computed from: the novelty the tempo search reads, its
// autocorrelation, and the low- and high-band onset curves with theirs. Built once per clip.
class TempoEvidence {
  public:
    // `low_band`/`high_band` may be empty (an activation without band features, as the
    // learned one): their combs then read the novelty's.
    TempoEvidence(const std::vector<float>& novelty, std::vector<double> novelty_acf,
                  const std::vector<float>& low_band, const std::vector<float>& high_band,
                  double frame_rate_hz, const TempoCandidateParams& p = {});

    TempoFeatures features(double bpm, double prior_center_bpm, double prior_width_octaves) const;

    // Novelty peaks per second (local maxima above the mean): the onset rate.
    double onsets_per_s() const { return onsets_per_s_; }

  private:
    double beat_contrast(double period_frames) const;

    const std::vector<float>& novelty_;
    std::vector<double> acf_, low_acf_, high_acf_;
    double fps_;
    double onsets_per_s_ = 0;
    TempoCandidateParams p_;
};

// The flux of bands first..last summed, detrended over `window` frames and rectified.
std::vector<float> band_onsets(const OnsetFeatures& f, int first_band, int last_band, int window);

// Value of an autocorrelation at a fractional lag: the better of the two neighbouring lags,
// since beat periods are rarely a whole number of frames. 0 outside the computed lags.
double acf_at(const std::vector<double>& acf, double lag);

// Mean of acf_at over lag, 2 lag, ... harmonics lag (those inside the computed lags).
double comb_at(const std::vector<double>& acf, double lag, int harmonics);

}  // namespace choreoseg::audio

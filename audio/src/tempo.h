// SPDX-License-Identifier: GPL-3.0-or-later
// Tempo from the periodicity of the onset novelty: autocorrelation + comb, a dance prior,
// explicit octave / 3:2 / 4:3 candidate scoring, and a local tempo path over time.
#pragma once

#include <optional>
#include <vector>

#include "tempo_candidates.h"
#include "tempo_level_model.h"
#include "choreoseg/audio/bpm_check.h"

namespace choreoseg::audio {

struct TempoParams {
    double prior_center_bpm = 130.0;    // dance material centres nearer 130 than 120 (notes)
    double prior_sigma_octaves = 0.9;   // broad: the prior breaks ties, it does not pick tempi
    double grid_step_pct = 0.5;         // candidate tempo spacing, finer than Acc1's 4% tolerance
    int comb_harmonics = 4;             // beat, half-bar, 3 beats, bar: the comb's teeth
    double subdivision_weight = 2.0;    // weight of "beat subdivides in two, not three" evidence
    double candidate_refine_pct = 4.0;  // a candidate ratio may land this far from a comb peak
    double local_window_s = 8.0;       // local tempo window: two bars at 60 BPM
    double local_hop_s = 1.0;          // local tempo resolution in time
    double local_range_octaves = 0.5;  // local tempo stays within +-half an octave of global
    // Beyond +-19% of the global tempo (where 4:3 and 3:2, the other metrical levels, lie) a
    // window may only go while the global period has lost its own support there: its comb
    // emission is scaled by (1 - the window's comb at the global period / the window's best).
    // A real tempo step leaves the old period unsupported; syncopated accents over a steady
    // pulse do not (on the rumba DANCE_R_2 the path moved to 4:3 of the beat without this).
    double local_free_octaves = 0.25;
    double local_change_cost_per_pct = 0.02;  // Viterbi cost per 1% tempo change between windows
    double local_jump_cost = 1.5;   // fixed cost of a tempo change larger than smooth drift
    double local_smooth_pct = 3.0;  // changes up to this are drift, beyond it a jump
};

// The band onset curves the metrical-level features read (tempo_candidates.h); empty when
// the activation has none.
struct TempoBands {
    std::vector<float> low, high;
};

struct TempoCandidate {
    double bpm = 0;
    TempoFeatures features{};
};

struct TempoEstimate {
    double bpm = 0;
    double confidence = 0;   // 0..1
    double periodicity = 0;  // normalised autocorrelation at the beat period
    // Free listening with a level model: every candidate and its softmax probability, most
    // probable first.
    std::vector<TempoLevel> levels;
};

// Normalised autocorrelation (1 at lag 0, unbiased) of the mean-removed signal, lags 0..max_lag.
std::vector<double> autocorrelation(const float* x, std::size_t n, std::size_t max_lag);

class TempoEstimator {
  public:
    // With `level_model` the metrical level of free listening (octave, 3:2, 4:3) is the
    // model's best-scoring candidate; without it, the comb-and-prior rule below decides.
    TempoEstimator(double frame_rate_hz, double min_bpm, double max_bpm, const TempoParams& p = {},
                   const TempoLevelModel* level_model = nullptr);

    // Global tempo of the novelty and its periodicity (the no-beat gate's statistic, judged by
    // the caller); nullopt only when the novelty is too short for three beats.
    // With `hold_bpm` the tempo is searched only within +-hold_pct of it.
    std::optional<TempoEstimate> global(const std::vector<float>& novelty,
                                        std::optional<double> hold_bpm = std::nullopt,
                                        double hold_pct = 6.0, const TempoBands& bands = {}) const;

    // The metrical-level candidates of free listening: the strongest comb peak under the
    // prior and its x2, x1/2, x3/2, x2/3, x3, x1/3, x4/3, x3/4 relatives inside the tempo range,
    // each moved to the best comb value within candidate_refine_pct, with their features.
    std::vector<TempoCandidate> level_candidates(const std::vector<float>& novelty,
                                                 const TempoBands& bands = {}) const;

    // Beat period in frames for every frame, following drift and tempo changes around `bpm`.
    std::vector<double> local_period(const std::vector<float>& novelty, double bpm,
                                     std::optional<double> hold_pct = std::nullopt) const;

  private:
    std::vector<double> novelty_acf(const std::vector<float>& novelty, double lo) const;
    double strongest_under_prior(const std::vector<double>& acf, double lo, double hi,
                                 bool use_prior) const;
    double refine(const std::vector<double>& acf, double bpm, double lo, double hi) const;
    std::vector<TempoCandidate> candidates_from(const std::vector<float>& novelty,
                                                const std::vector<double>& acf, double base,
                                                const TempoBands& bands) const;
    double rule_choice(const std::vector<double>& acf, double best_bpm) const;
    double prior(double bpm) const;
    double fps_, min_bpm_, max_bpm_;
    TempoParams p_;
    const TempoLevelModel* level_model_;
};

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// Beat-tracking scores under the MIREX conventions, numerically equal to mir_eval 0.7's
// `mir_eval.beat` (Davies, Degara & Plumbley, "Evaluation Methods for Musical Audio Beat
// Tracking Algorithms", C4DM-TR-09-06, 2009), plus downbeat F-measure and tempo Acc1/Acc2.
//
// Every function takes times in seconds, finite and strictly increasing (std::invalid_argument
// otherwise). The per-metric functions score the lists as given; score_beats() first drops the
// beats before `trim_before_s`, as the MIREX protocol does.
// Goto's binary score, which mir_eval also reports, is not computed: nobody we compare with
// quotes it, and it is a pass/fail heuristic rather than a graded score.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace choreoseg::fusion {

struct BeatMetricParams {
    // Listeners (and trackers) need a few bars to lock on; MIREX ignores the first 5 s.
    double trim_before_s = 5.0;
    // A beat within ±70 ms of an annotation counts as a hit (MIREX F-measure).
    double f_measure_window_s = 0.07;
    // Width of Cemgil's Gaussian error window; 40 ms is the published value.
    double cemgil_sigma_s = 0.04;
    // McKinney's P-score correlates within ±20% of the median annotated beat interval.
    double p_score_window_fraction = 0.2;
    // Continuity: a beat is correct when its offset is within 17.5% of the annotated interval...
    double continuity_phase_fraction = 0.175;
    // ...and the estimated interval is within 17.5% of the annotated one (Hainsworth, Klapuri).
    double continuity_period_fraction = 0.175;
    // Beat-error histogram bins for information gain; odd, so one bin is centred on zero.
    int information_gain_bins = 41;
};

struct PrecisionRecall {
    std::size_t matched = 0;
    double precision = 0.0;
    double recall = 0.0;
    double f_measure = 0.0;
};

struct CemgilScores {
    double correct_level = 0.0;  // against the annotations as given
    double best_level = 0.0;     // best over the metrical variations (off-beat, double, half)
};

struct ContinuityScores {
    double cmlc = 0.0;  // correct metric level, longest continuous correct run
    double cmlt = 0.0;  // correct metric level, all correct beats
    double amlc = 0.0;  // any metric level (best variation), continuous
    double amlt = 0.0;  // any metric level, total
};

struct BeatScores {
    std::size_t reference_count = 0;  // after trimming
    std::size_t estimated_count = 0;
    PrecisionRecall f;
    CemgilScores cemgil;
    double p_score = 0.0;
    ContinuityScores continuity;
    double information_gain = 0.0;  // normalised to [0, 1] as mir_eval reports it
};

// The beats at or after `min_time_s`.
std::vector<double> trim_beats(const std::vector<double>& beats, double min_time_s);

// The annotations at the five metric levels the "any metric level" scores accept, in this
// order: as given, off-beat (midpoints), double tempo, half tempo on odd beats (1st, 3rd, ...),
// half tempo on even beats (2nd, 4th, ...).
std::array<std::vector<double>, 5> metrical_variations(const std::vector<double>& reference);

// A maximum one-to-one matching of estimates to annotations within ±window_s.
PrecisionRecall match_within_window(const std::vector<double>& reference,
                                    const std::vector<double>& estimated, double window_s);

CemgilScores cemgil(const std::vector<double>& reference, const std::vector<double>& estimated,
                    double sigma_s);

double p_score(const std::vector<double>& reference, const std::vector<double>& estimated,
               double window_fraction);

ContinuityScores continuity(const std::vector<double>& reference,
                            const std::vector<double>& estimated, double phase_fraction,
                            double period_fraction);

// Information gain (Davies et al.): how peaked the histogram of beat errors (in beat periods)
// is, against a uniform one, normalised to [0, 1]. Follows mir_eval 0.7 exactly, including its
// handling of an event before the first anchor (it measures that error against the distance
// from the last anchor to the first), which is why a constant 30 ms offset scores about 0.97
// rather than 1. Kept so our numbers can be compared with published ones.
double information_gain(const std::vector<double>& reference,
                        const std::vector<double>& estimated, int bins);

// All of the above on trimmed lists.
BeatScores score_beats(const std::vector<double>& reference, const std::vector<double>& estimated,
                       const BeatMetricParams& params = {});

// Downbeat F-measure: the beat F-measure's matching applied to downbeats, after the same trim.
PrecisionRecall score_downbeats(const std::vector<double>& reference,
                                const std::vector<double>& estimated,
                                const BeatMetricParams& params = {});

// Tempo accuracy (Gouyon et al. 2006, as madmom evaluates it): 1 when the estimate is within
// `tolerance_fraction` of the annotated tempo (Acc1), or of 1, 2, 1/2, 3 or 1/3 times it (Acc2);
// else 0. Both tempi must be positive and finite.
inline constexpr double kTempoToleranceFraction = 0.04;  // ±4%, the ISMIR 2004 contest's value
double tempo_accuracy1(double estimated_bpm, double reference_bpm,
                       double tolerance_fraction = kTempoToleranceFraction);
double tempo_accuracy2(double estimated_bpm, double reference_bpm,
                       double tolerance_fraction = kTempoToleranceFraction);

}  // namespace choreoseg::fusion

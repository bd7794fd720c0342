// SPDX-License-Identifier: GPL-3.0-or-later
// The definitions follow mir_eval 0.7 (mir_eval/beat.py) wherever it makes a choice, down to
// its floating-point order of operations, so our numbers equal the ones the field publishes.
// Where mir_eval departs from the technical report, the comment says so.
#include "choreoseg/eval/beat_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace choreoseg::fusion {

namespace {

using Times = std::vector<double>;

void require_increasing(const Times& t, const char* what) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]))
            throw std::invalid_argument(std::string(what) + " time " + std::to_string(i) +
                                        " is not finite");
        if (i > 0 && !(t[i] > t[i - 1]))
            throw std::invalid_argument(std::string(what) + " times are not strictly increasing at " +
                                        std::to_string(i));
    }
}

void require_both(const Times& ref, const Times& est) {
    require_increasing(ref, "reference");
    require_increasing(est, "estimated");
}

// Index of the element of sorted `t` nearest to x; the first one on a tie (as numpy's argmin).
std::size_t nearest_index(const Times& t, double x) {
    const auto it = std::lower_bound(t.begin(), t.end(), x);
    std::size_t i = static_cast<std::size_t>(it - t.begin());
    if (i == t.size()) return t.size() - 1;
    if (i > 0 && std::abs(x - t[i - 1]) <= std::abs(x - t[i])) --i;
    // Rounding can make neighbouring distances equal; argmin keeps the earliest.
    while (i > 0 && std::abs(x - t[i - 1]) == std::abs(x - t[i])) --i;
    return i;
}

double nearest_distance(const Times& t, double x) { return std::abs(x - t[nearest_index(t, x)]); }

// The fraction of correct beats and the longest run of them, out of `slots`.
struct RunStats {
    double longest_fraction = 0.0;
    double total_fraction = 0.0;
};

RunStats run_stats(const std::vector<bool>& correct) {
    std::size_t longest = 0, run = 0, total = 0;
    for (bool c : correct) {
        run = c ? run + 1 : 0;
        longest = std::max(longest, run);
        total += c ? 1 : 0;
    }
    const double n = static_cast<double>(correct.size());
    return {static_cast<double>(longest) / n, static_cast<double>(total) / n};
}

// Continuity against one metric level of the annotations. An estimate is correct when its
// nearest annotation is still unclaimed, its offset from it is a small fraction of the
// annotated interval (phase), and its own interval matches the annotated one (period).
// For the first estimate or the first annotation the intervals are taken looking forward,
// elsewhere looking back. There are max(#annotations, #estimates) slots, so missing beats
// count against both the total and the longest run.
RunStats continuity_at_level(const Times& ref, const Times& est, double phase_fraction,
                             double period_fraction) {
    const std::size_t slots = std::max(ref.size(), est.size());
    std::vector<bool> claimed(ref.size(), false);
    std::vector<bool> correct(slots, false);
    for (std::size_t m = 0; m < est.size(); ++m) {
        const std::size_t k = nearest_index(ref, est[m]);
        if (claimed[k]) continue;
        const double offset = std::abs(est[m] - ref[k]);
        double phase = 0.0, period = 0.0;
        if (m == 0 || k == 0) {
            double ref_interval = 0.0;  // a single annotation has no interval
            if (k + 1 < ref.size()) ref_interval = ref[k + 1] - ref[k];
            else if (k > 0) ref_interval = ref[k] - ref[k - 1];
            const double est_interval =
                m + 1 < est.size() ? est[m + 1] - est[m] : est[m] - est[m - 1];
            if (ref_interval == 0.0) {
                // mir_eval's convention for a level without an interval: never within tolerance.
                phase = offset == 0.0 ? 1.0 : HUGE_VAL;
                period = est_interval == 0.0 ? 0.0 : HUGE_VAL;
            } else {
                phase = std::abs(offset / ref_interval);
                period = std::abs(1.0 - est_interval / ref_interval);
            }
        } else {
            const double ref_interval = ref[k] - ref[k - 1];
            const double est_interval = est[m] - est[m - 1];
            phase = std::abs(offset / ref_interval);
            period = std::abs(1.0 - est_interval / ref_interval);
        }
        if (phase < phase_fraction && period < period_fraction) {
            claimed[k] = true;
            correct[m] = true;
        }
    }
    return run_stats(correct);
}

// Entropy (bits) of the histogram of each event's error relative to its nearest anchor,
// measured in beat periods and wrapped into [-0.5, 0.5].
double beat_error_entropy(const Times& anchors, const Times& events, int bins) {
    const std::size_t last = anchors.size() - 1;
    std::vector<double> errors;
    errors.reserve(events.size());
    for (double e : events) {
        const std::size_t k = nearest_index(anchors, e);
        const double signed_error = e - anchors[k];
        double half_interval = 0.0;
        if (k == last) {
            half_interval = 0.5 * (anchors[last] - anchors[last - 1]);
        } else if (signed_error < 0) {
            // For an event before the first anchor mir_eval 0.7 indexes anchors[-1], i.e. uses
            // (first - last) / 2; we keep that so the scores stay comparable with published ones.
            const std::size_t before = k == 0 ? last : k - 1;
            half_interval = 0.5 * (anchors[k] - anchors[before]);
        } else {
            half_interval = 0.5 * (anchors[k + 1] - anchors[k]);
        }
        const double in_periods = 0.5 * signed_error / half_interval;
        // numpy's mod(x + 0.5, -1) + 0.5: the remainder takes the divisor's sign.
        double wrapped = std::fmod(in_periods + 0.5, -1.0);
        if (wrapped > 0.0) wrapped -= 1.0;
        errors.push_back(wrapped + 0.5);
    }
    // Edges as numpy.linspace(-0.5, 0.5, bins + 1) computes them; each bin is [lo, hi) but the
    // last also holds 0.5, as numpy.histogram counts.
    const double step = 1.0 / bins;
    std::vector<double> edges(static_cast<std::size_t>(bins) + 1);
    for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = static_cast<double>(i) * step + -0.5;
    edges.back() = 0.5;
    std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
    double counted = 0.0;
    for (double x : errors) {
        if (!(x >= edges.front() && x <= edges.back())) continue;
        std::size_t b = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), x) -
                                                 edges.begin()) - 1;
        b = std::min(b, counts.size() - 1);
        counts[b] += 1.0;
        counted += 1.0;
    }
    double entropy = 0.0;
    for (double c : counts) {
        const double p = c / counted;
        if (p > 0.0) entropy -= p * std::log2(p);
    }
    return entropy;
}

}  // namespace

Times trim_beats(const Times& beats, double min_time_s) {
    Times kept;
    for (double t : beats)
        if (t >= min_time_s) kept.push_back(t);
    return kept;
}

std::array<Times, 5> metrical_variations(const Times& reference) {
    std::array<Times, 5> v;
    Times& original = v[0];
    Times& off_beat = v[1];
    Times& doubled = v[2];
    Times& half_odd = v[3];
    Times& half_even = v[4];
    original = reference;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        if (i > 0) {
            // numpy.interp's midpoint: slope * 0.5 + left.
            const double mid = (reference[i] - reference[i - 1]) / 1.0 * 0.5 + reference[i - 1];
            off_beat.push_back(mid);
            doubled.push_back(mid);
        }
        doubled.push_back(reference[i]);
        (i % 2 == 0 ? half_odd : half_even).push_back(reference[i]);
    }
    return v;
}

PrecisionRecall match_within_window(const Times& reference, const Times& estimated,
                                    double window_s) {
    require_both(reference, estimated);
    PrecisionRecall r;
    if (reference.empty() || estimated.empty()) return r;
    // Each estimate can pair with a contiguous run of annotations, and the runs move forward
    // with the estimates, so pairing each estimate with the earliest free annotation in its
    // run is a maximum matching (the same size mir_eval's Hopcroft-Karp finds).
    std::size_t next_free = 0;
    for (double e : estimated) {
        const double lo = e - window_s, hi = e + window_s;  // mir_eval's bounds, inclusive
        while (next_free < reference.size() && reference[next_free] < lo) ++next_free;
        if (next_free < reference.size() && reference[next_free] <= hi) {
            ++r.matched;
            ++next_free;
        }
    }
    r.precision = static_cast<double>(r.matched) / static_cast<double>(estimated.size());
    r.recall = static_cast<double>(r.matched) / static_cast<double>(reference.size());
    if (r.precision != 0.0 || r.recall != 0.0)
        r.f_measure = 2.0 * r.precision * r.recall / (r.precision + r.recall);
    return r;
}

CemgilScores cemgil(const Times& reference, const Times& estimated, double sigma_s) {
    require_both(reference, estimated);
    CemgilScores s;
    if (reference.empty() || estimated.empty()) return s;
    const double two_sigma_sq = 2.0 * (sigma_s * sigma_s);
    bool first = true;
    for (const Times& level : metrical_variations(reference)) {
        double sum = 0.0;
        for (double b : level) {
            const double d = nearest_distance(estimated, b);
            sum += std::exp(-(d * d) / two_sigma_sq);
        }
        const double score =
            sum / (0.5 * static_cast<double>(estimated.size() + level.size()));
        if (first) s.correct_level = score;
        s.best_level = first ? score : std::max(s.best_level, score);
        first = false;
    }
    return s;
}

double p_score(const Times& reference, const Times& estimated, double window_fraction) {
    require_both(reference, estimated);
    if (reference.size() < 2 || estimated.size() < 2) return 0.0;
    // McKinney's P-score correlates impulse trains sampled at 100 Hz; summing the correlation
    // over small lags is counting the pairs of impulses that lie within the window.
    constexpr double kTrainRateHz = 100.0;
    const double origin = std::min(reference.front(), estimated.front());
    auto impulses = [&](const Times& t) {
        std::vector<std::int64_t> idx;
        for (double x : t) {
            const auto i = static_cast<std::int64_t>(std::ceil((x - origin) * kTrainRateHz));
            if (idx.empty() || idx.back() != i) idx.push_back(i);  // one impulse per sample
        }
        return idx;
    };
    const auto ref_idx = impulses(reference);
    const auto est_idx = impulses(estimated);
    std::vector<double> intervals;
    for (std::size_t i = 1; i < ref_idx.size(); ++i)
        intervals.push_back(static_cast<double>(ref_idx[i] - ref_idx[i - 1]));
    std::int64_t window = 0;
    if (!intervals.empty()) {
        std::sort(intervals.begin(), intervals.end());
        const std::size_t n = intervals.size();
        const double median =
            n % 2 ? intervals[n / 2] : (intervals[n / 2 - 1] + intervals[n / 2]) / 2.0;
        window = static_cast<std::int64_t>(std::nearbyint(window_fraction * median));  // half to even
    }
    std::size_t pairs = 0;
    std::size_t lo = 0;
    for (std::int64_t e : est_idx) {
        while (lo < ref_idx.size() && ref_idx[lo] < e - window) ++lo;
        for (std::size_t j = lo; j < ref_idx.size() && ref_idx[j] <= e + window; ++j) ++pairs;
    }
    return static_cast<double>(pairs) /
           static_cast<double>(std::max(reference.size(), estimated.size()));
}

ContinuityScores continuity(const Times& reference, const Times& estimated, double phase_fraction,
                            double period_fraction) {
    require_both(reference, estimated);
    ContinuityScores s;
    if (reference.size() < 2 || estimated.size() < 2) return s;
    bool first = true;
    for (const Times& level : metrical_variations(reference)) {
        const RunStats r = continuity_at_level(level, estimated, phase_fraction, period_fraction);
        if (first) {
            s.cmlc = r.longest_fraction;
            s.cmlt = r.total_fraction;
        }
        s.amlc = first ? r.longest_fraction : std::max(s.amlc, r.longest_fraction);
        s.amlt = first ? r.total_fraction : std::max(s.amlt, r.total_fraction);
        first = false;
    }
    return s;
}

double information_gain(const Times& reference, const Times& estimated, int bins) {
    require_both(reference, estimated);
    if (bins < 1) throw std::invalid_argument("information gain needs at least one bin");
    if (reference.size() < 2 || estimated.size() < 2) return 0.0;
    // The more peaked of the two error histograms (estimates against annotations and back),
    // as a gain over the uniform histogram's log2(bins) bits, normalised.
    const double forward = beat_error_entropy(reference, estimated, bins);
    const double backward = beat_error_entropy(estimated, reference, bins);
    const double uniform = std::log2(static_cast<double>(bins));
    return (uniform - std::max(forward, backward)) / uniform;
}

BeatScores score_beats(const Times& reference, const Times& estimated,
                       const BeatMetricParams& params) {
    require_both(reference, estimated);  // before trimming, which would hide a NaN
    const Times ref = trim_beats(reference, params.trim_before_s);
    const Times est = trim_beats(estimated, params.trim_before_s);
    BeatScores s;
    s.reference_count = ref.size();
    s.estimated_count = est.size();
    s.f = match_within_window(ref, est, params.f_measure_window_s);
    s.cemgil = cemgil(ref, est, params.cemgil_sigma_s);
    s.p_score = p_score(ref, est, params.p_score_window_fraction);
    s.continuity =
        continuity(ref, est, params.continuity_phase_fraction, params.continuity_period_fraction);
    s.information_gain = information_gain(ref, est, params.information_gain_bins);
    return s;
}

PrecisionRecall score_downbeats(const Times& reference, const Times& estimated,
                                const BeatMetricParams& params) {
    require_both(reference, estimated);
    return match_within_window(trim_beats(reference, params.trim_before_s),
                               trim_beats(estimated, params.trim_before_s),
                               params.f_measure_window_s);
}

namespace {
void require_tempo(double bpm, const char* what) {
    if (!(std::isfinite(bpm) && bpm > 0.0))
        throw std::invalid_argument(std::string(what) + " tempo must be positive and finite");
}
bool within(double estimated_bpm, double target_bpm, double tolerance_fraction) {
    return std::abs(1.0 - estimated_bpm / target_bpm) <= tolerance_fraction;
}
}  // namespace

double tempo_accuracy1(double estimated_bpm, double reference_bpm, double tolerance_fraction) {
    require_tempo(estimated_bpm, "estimated");
    require_tempo(reference_bpm, "reference");
    return within(estimated_bpm, reference_bpm, tolerance_fraction) ? 1.0 : 0.0;
}

double tempo_accuracy2(double estimated_bpm, double reference_bpm, double tolerance_fraction) {
    require_tempo(estimated_bpm, "estimated");
    require_tempo(reference_bpm, "reference");
    // Octave errors (half, double) and the triple-meter confusions (third, triple) are forgiven.
    for (double factor : {1.0, 2.0, 0.5, 3.0, 1.0 / 3.0})
        if (within(estimated_bpm, reference_bpm * factor, tolerance_fraction)) return 1.0;
    return 0.0;
}

}  // namespace choreoseg::fusion

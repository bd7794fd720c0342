// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/offset_estimation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace choreoseg::fusion {

namespace {
// Mean kernel value of the events shifted by `offset`, each scored by its distance in local
// beat periods to the nearest beat; events outside the beats score nothing.
double alignment_score(const std::vector<double>& beats, const std::vector<double>& events,
                       double offset, double kernel_beats) {
    const double inv_two_var = 1.0 / (2.0 * kernel_beats * kernel_beats);
    const double lo = beats.front() - 0.5 * (beats[1] - beats[0]);
    const double hi = beats.back() + 0.5 * (beats.back() - beats[beats.size() - 2]);
    double sum = 0.0;
    auto it = beats.begin();
    for (double e : events) {  // events sorted: the lower bound only moves forward
        const double t = e + offset;
        if (t < lo || t > hi) continue;
        it = std::lower_bound(it, beats.end(), t);
        const auto i = static_cast<std::size_t>(it - beats.begin());
        double d, period;
        if (i == 0) {
            d = beats[0] - t;
            period = beats[1] - beats[0];
        } else if (i == beats.size()) {
            d = t - beats.back();
            period = beats.back() - beats[i - 2];
        } else {
            const double before = t - beats[i - 1];
            const double after = beats[i] - t;
            d = std::min(before, after);
            period = beats[i] - beats[i - 1];
        }
        const double x = d / period;
        sum += std::exp(-x * x * inv_two_var);
    }
    return sum / static_cast<double>(events.size());
}
// Two seconds: several beats at any dance tempo, short enough to keep where a dance starts.
constexpr double kEnvelopeSmoothingS = 2.0;

// Box-averages an envelope onto a grid at rate_hz starting at its start_s (bins without
// samples take the previous value).
std::vector<double> resample(const ActivityEnvelope& e, double rate_hz) {
    if (e.values.empty() || !(e.rate_hz > 0.0)) return {};
    const double dur = static_cast<double>(e.values.size()) / e.rate_hz;
    const auto n = static_cast<std::size_t>(std::ceil(dur * rate_hz));
    std::vector<double> sum(n, 0.0), cnt(n, 0.0);
    for (std::size_t k = 0; k < e.values.size(); ++k) {
        auto b = static_cast<std::size_t>(static_cast<double>(k) / e.rate_hz * rate_hz);
        if (b >= n) b = n - 1;
        sum[b] += e.values[k];
        cnt[b] += 1.0;
    }
    for (std::size_t b = 0; b < n; ++b)
        sum[b] = cnt[b] > 0 ? sum[b] / cnt[b] : (b > 0 ? sum[b - 1] : 0.0);
    // A centred moving average over kEnvelopeSmoothingS: beat-rate detail flips sign every half
    // beat (novelty peaks on beats where weight effort has its minima), so only the slower
    // swell and rest of activity is compared; the beat phase is the phase score's job.
    const auto half = static_cast<std::size_t>(kEnvelopeSmoothingS * rate_hz / 2.0);
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t b = 0; b < n; ++b) prefix[b + 1] = prefix[b] + sum[b];
    std::vector<double> out(n);
    for (std::size_t b = 0; b < n; ++b) {
        const std::size_t lo = b > half ? b - half : 0, hi = std::min(n, b + half + 1);
        out[b] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    }
    return out;
}

double correlation_at(const std::vector<double>& a, const std::vector<double>& m, long lag) {
    // motion sample i sits at audio sample i + lag
    const long lo = std::max(0L, -lag);
    const long hi = std::min(static_cast<long>(m.size()), static_cast<long>(a.size()) - lag);
    if (hi - lo < static_cast<long>(m.size() / 2) || hi - lo < 4) return 0.0;
    double sa = 0, sm = 0;
    for (long i = lo; i < hi; ++i) {
        sa += a[static_cast<std::size_t>(i + lag)];
        sm += m[static_cast<std::size_t>(i)];
    }
    const double n = static_cast<double>(hi - lo);
    const double ma = sa / n, mm = sm / n;
    double sab = 0, saa = 0, smm = 0;
    for (long i = lo; i < hi; ++i) {
        const double x = a[static_cast<std::size_t>(i + lag)] - ma,
                     y = m[static_cast<std::size_t>(i)] - mm;
        sab += x * y;
        saa += x * x;
        smm += y * y;
    }
    return (saa > 0 && smm > 0) ? sab / std::sqrt(saa * smm) : 0.0;
}

// Correlation at every whole lag from lag_lo to lag_hi (in envelope samples).
std::vector<double> correlations(const ActivityEnvelope& audio, const ActivityEnvelope& motion,
                                 long lag_lo, long lag_hi, double rate_hz, long& lag0) {
    const auto a = resample(audio, rate_hz);
    const auto m = resample(motion, rate_hz);
    // Starts that are not on the envelope grid shift every lag by the same amount.
    lag0 = lag_lo;
    std::vector<double> out;
    for (long l = lag_lo; l <= lag_hi; ++l)
        out.push_back(a.empty() || m.empty() ? 0.0 : correlation_at(a, m, l));
    return out;
}

// Where between the scan's steps the score peaks: a parabola through the best step and its
// two neighbours. The score is a sum of smooth kernels, so its top is a parabola to well
// below a step; without this the offset is quantised to the step (up to half of it off).
// 0 at either end of the scan or on a plateau (no curvature), where the best step stays.
double sub_step_peak_s(const std::vector<double>& offsets, const std::vector<double>& scores, std::size_t best) {
    if (best == 0 || best + 1 >= scores.size()) return 0.0;
    const double a = scores[best - 1], b = scores[best], c = scores[best + 1];
    const double curvature = a - 2.0 * b + c;
    if (!(curvature < 0.0)) return 0.0;
    const double step = offsets[best + 1] - offsets[best];
    return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) * step;
}

// The best offset of a scan, its runner-up at least half a beat away, and the confidences.
OffsetEstimate summarise(const std::vector<double>& offsets, const std::vector<double>& scores,
                         const std::vector<double>& phase_scores, const std::vector<double>& beats,
                         const OffsetSearch& s) {
    // Best score; among (near-)equal scores the offset nearest the centre, which is what a
    // caller who gives a centre expects when whole-beat shifts cannot be told apart.
    constexpr double kTieScore = 1e-9;
    std::size_t best = 0;
    for (std::size_t i = 1; i < scores.size(); ++i) {
        if (scores[i] > scores[best] + kTieScore ||
            (std::fabs(scores[i] - scores[best]) <= kTieScore &&
             std::fabs(offsets[i] - s.center_s) < std::fabs(offsets[best] - s.center_s)))
            best = i;
    }
    OffsetEstimate out;
    out.offset_s = offsets[best] + sub_step_peak_s(offsets, scores, best);
    out.score = scores[best];
    // Median beat period: "half a beat away" for the runner-up.
    std::vector<double> periods;
    for (std::size_t i = 1; i < beats.size(); ++i) periods.push_back(beats[i] - beats[i - 1]);
    std::nth_element(periods.begin(), periods.begin() + static_cast<long>(periods.size() / 2),
                     periods.end());
    const double half_beat = 0.5 * periods[periods.size() / 2];
    bool any = false;
    for (std::size_t i = 0; i < scores.size(); ++i) {
        if (std::fabs(offsets[i] - out.offset_s) < half_beat) continue;
        if (!any || scores[i] > out.runner_up_score) {
            out.runner_up_score = scores[i];
            out.runner_up_offset_s = offsets[i];
            any = true;
        }
    }
    out.whole_beat_margin =
        out.score > 0.0 ? std::clamp((out.score - out.runner_up_score) / out.score, 0.0, 1.0)
                        : 0.0;
    // Chance: the mean kernel value for a uniformly random beat phase in [-0.5, 0.5] beats.
    const double chance = s.kernel_beats * std::sqrt(2.0 * std::numbers::pi) *
                          std::erf(0.5 / (s.kernel_beats * std::numbers::sqrt2));
    out.confidence = std::clamp((phase_scores[best] - chance) / (1.0 - chance), 0.0, 1.0);
    return out;
}
}  // namespace

OffsetEstimate estimate_offset_from_grids(const audio::BeatGrid& heard, const audio::BeatGrid& motion,
                                          const OffsetSearch& s, const GridAlignmentWeights& w) {
    if (heard.beats.size() < 2) throw std::invalid_argument("offset estimation needs at least two heard beats");
    if (motion.beats.empty()) throw std::invalid_argument("offset estimation needs motion beats");
    if (!(s.step_s > 0.0) || !(s.range_s >= 0.0) || !(s.kernel_beats > 0.0))
        throw std::invalid_argument("offset search: step, range and kernel must be positive");
    const auto heard_eights = heard.eight_count_times();
    const auto motion_eights = motion.eight_count_times();
    const bool eights = heard_eights.size() >= 2 && !motion_eights.empty() && w.eight_count_weight > 0.0;
    // The same width in beats for the 8-count kernel, whose unit is one 8-count.
    const double eight_kernel = s.kernel_beats / (2.0 * std::max(1, heard.meter));

    const auto steps = static_cast<long>(std::floor(s.range_s / s.step_s + 1e-9));
    std::vector<double> offsets, scores, phase_scores;
    for (long k = -steps; k <= steps; ++k) {
        const double o = s.center_s + static_cast<double>(k) * s.step_s;
        const double phase = alignment_score(heard.beats, motion.beats, o, s.kernel_beats);
        double score = phase;
        if (eights) score += w.eight_count_weight * alignment_score(heard_eights, motion_eights, o, eight_kernel);
        offsets.push_back(o);
        scores.push_back(score);
        phase_scores.push_back(phase);
    }
    return summarise(offsets, scores, phase_scores, heard.beats, s);
}

double envelope_correlation(const ActivityEnvelope& audio, const ActivityEnvelope& motion,
                            double offset_s, double rate_hz) {
    const double lag = (offset_s + motion.start_s - audio.start_s) * rate_hz;
    long lag0 = 0;
    const auto lo = static_cast<long>(std::floor(lag));
    const auto c = correlations(audio, motion, lo, lo + 1, rate_hz, lag0);
    const double f = lag - static_cast<double>(lo);
    return (1.0 - f) * c[0] + f * c[1];
}

OffsetEstimate estimate_offset(const std::vector<double>& beats,
                               const std::vector<double>& events_in, const OffsetSearch& s,
                               const ActivityEnvelope* audio_env,
                               const ActivityEnvelope* motion_env) {
    if (beats.size() < 2)
        throw std::invalid_argument("offset estimation needs at least two audio beats");
    if (events_in.empty()) throw std::invalid_argument("offset estimation needs motion events");
    if (!(s.step_s > 0.0) || !(s.range_s >= 0.0) || !(s.kernel_beats > 0.0))
        throw std::invalid_argument("offset search: step, range and kernel must be positive");
    std::vector<double> events = events_in;
    std::sort(events.begin(), events.end());

    const auto steps = static_cast<long>(std::floor(s.range_s / s.step_s + 1e-9));
    std::vector<double> offsets, scores, phase_scores;
    offsets.reserve(static_cast<std::size_t>(2 * steps + 1));
    scores.reserve(offsets.capacity());
    std::vector<double> corr;
    long lag0 = 0;
    const bool use_env = audio_env && motion_env && s.envelope_weight > 0.0;
    const double shift_s = use_env ? motion_env->start_s - audio_env->start_s : 0.0;
    if (use_env) {
        const auto lo =
            static_cast<long>(std::floor((s.center_s - s.range_s + shift_s) * s.envelope_rate_hz)) -
            1;
        const auto hi =
            static_cast<long>(std::ceil((s.center_s + s.range_s + shift_s) * s.envelope_rate_hz)) +
            1;
        corr = correlations(*audio_env, *motion_env, lo, hi, s.envelope_rate_hz, lag0);
    }
    for (long k = -steps; k <= steps; ++k) {
        const double o = s.center_s + static_cast<double>(k) * s.step_s;
        offsets.push_back(o);
        double score = alignment_score(beats, events, o, s.kernel_beats);
        phase_scores.push_back(score);
        if (use_env) {
            const double lag = (o + shift_s) * s.envelope_rate_hz - static_cast<double>(lag0);
            const auto i = static_cast<std::size_t>(
                std::clamp(std::floor(lag), 0.0, static_cast<double>(corr.size() - 2)));
            const double f = std::clamp(lag - static_cast<double>(i), 0.0, 1.0);
            const double r = (1.0 - f) * corr[i] + f * corr[i + 1];
            score *= 1.0 + s.envelope_weight * std::max(0.0, r);
        }
        scores.push_back(score);
    }
    return summarise(offsets, scores, phase_scores, beats, s);
}

}  // namespace choreoseg::fusion

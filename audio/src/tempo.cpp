// SPDX-License-Identifier: GPL-3.0-or-later
#include "tempo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace choreoseg::audio {

namespace {
// Lags summed side by side in one pass (eight sums in flight hide the adder's latency).
constexpr std::size_t kAcfLagsAtOnce = 8;
}  // namespace

std::vector<double> autocorrelation(const float* x, std::size_t n, std::size_t max_lag) {
    std::vector<double> acf(max_lag + 1, 0.0);
    if (n < 2) return acf;
    double mean = 0;
    for (std::size_t i = 0; i < n; ++i) mean += x[i];
    mean /= static_cast<double>(n);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - mean;
    const std::size_t last = std::min(max_lag, n - 1);
    std::size_t l = 0;
    // kAcfLagsAtOnce lags per pass over y: independent sums the CPU adds in parallel, where
    // one lag at a time waits on each addition. Each lag still adds its products in the order
    // i = 0, 1, ..., so every value is the same to the bit.
    for (; l + kAcfLagsAtOnce - 1 <= last; l += kAcfLagsAtOnce) {
        std::array<double, kAcfLagsAtOnce> s{};
        const std::size_t common = n - (l + kAcfLagsAtOnce - 1);  // terms every lag of the pass has
        for (std::size_t i = 0; i < common; ++i) {
            const double a = y[i];
            for (std::size_t j = 0; j < kAcfLagsAtOnce; ++j) s[j] += a * y[i + l + j];
        }
        for (std::size_t j = 0; j < kAcfLagsAtOnce; ++j) {
            for (std::size_t i = common; i + l + j < n; ++i) s[j] += y[i] * y[i + l + j];
            acf[l + j] = s[j] / static_cast<double>(n - l - j);
        }
    }
    for (; l <= last; ++l) {
        double s = 0;
        for (std::size_t i = 0; i + l < n; ++i) s += y[i] * y[i + l];
        acf[l] = s / static_cast<double>(n - l);
    }
    const double r0 = acf[0];
    if (r0 <= 1e-20) return std::vector<double>(max_lag + 1, 0.0);
    for (auto& v : acf) v /= r0;
    return acf;
}

TempoEstimator::TempoEstimator(double frame_rate_hz, double min_bpm, double max_bpm,
                               const TempoParams& p, const TempoLevelModel* level_model)
    : fps_(frame_rate_hz), min_bpm_(min_bpm), max_bpm_(max_bpm), p_(p), level_model_(level_model) {}

namespace {
double acf_linear(const std::vector<double>& acf, double lag) {
    const auto i = static_cast<std::size_t>(lag);
    if (i + 1 >= acf.size()) return i < acf.size() ? acf[i] : 0.0;
    const double f = lag - static_cast<double>(i);
    return (1 - f) * acf[i] + f * acf[i + 1];
}
// The metrical relatives of the periodicity peak the level decision chooses among.
constexpr double kLevelRatios[] = {1.0, 2.0, 0.5, 1.5, 2.0 / 3.0, 3.0, 1.0 / 3.0, 4.0 / 3.0, 0.75};
// Two refined candidates closer than this are one (the first ratio listed keeps it).
constexpr double kSameCandidatePct = 2.0;
}  // namespace

double TempoEstimator::prior(double bpm) const {
    const double z = std::log2(bpm / p_.prior_center_bpm) / p_.prior_sigma_octaves;
    return std::exp(-0.5 * z * z);
}

std::vector<double> TempoEstimator::novelty_acf(const std::vector<float>& novelty,
                                                double lo) const {
    const double max_lag_f = 60.0 * fps_ / std::min(lo, min_bpm_) * p_.comb_harmonics + 2;
    const auto max_lag = static_cast<std::size_t>(max_lag_f);
    return autocorrelation(novelty.data(), novelty.size(), std::min(max_lag, novelty.size() - 1));
}

double TempoEstimator::strongest_under_prior(const std::vector<double>& acf, double lo, double hi,
                                             bool use_prior) const {
    const double step = 1 + p_.grid_step_pct / 100;
    double best_bpm = 0, best = -1;
    for (double bpm = lo; bpm <= hi * 1.0001; bpm *= step) {
        const double s =
            comb_at(acf, 60.0 * fps_ / bpm, p_.comb_harmonics) * (use_prior ? prior(bpm) : 1.0);
        if (s > best) best = s, best_bpm = bpm;
    }
    return best_bpm;
}

// A ratio candidate moved to the best comb value nearby; 0 when none lies in [lo, hi].
double TempoEstimator::refine(const std::vector<double>& acf, double bpm, double lo,
                              double hi) const {
    double b = bpm, bs = -1;
    const double r = 1 + p_.candidate_refine_pct / 100;
    for (double x = bpm / r; x <= bpm * r; x *= 1.002) {
        if (x < lo || x > hi) continue;
        const double s = comb_at(acf, 60.0 * fps_ / x, p_.comb_harmonics);
        if (s > bs) bs = s, b = x;
    }
    return bs < 0 ? 0.0 : b;
}

std::vector<TempoCandidate> TempoEstimator::candidates_from(const std::vector<float>& novelty,
                                                            const std::vector<double>& acf,
                                                            double base,
                                                            const TempoBands& bands) const {
    std::vector<TempoCandidate> out;
    for (double r : kLevelRatios) {
        const double c = refine(acf, base * r, min_bpm_, max_bpm_);
        if (c <= 0) continue;
        const bool dup = std::any_of(out.begin(), out.end(), [&](const TempoCandidate& o) {
            return std::abs(c / o.bpm - 1) * 100 < kSameCandidatePct;
        });
        if (!dup) out.push_back({c, {}});
    }
    const TempoEvidence ev(novelty, acf, bands.low, bands.high, fps_);
    for (auto& c : out)
        c.features = ev.features(c.bpm, p_.prior_center_bpm, p_.prior_sigma_octaves);
    return out;
}

std::vector<TempoCandidate> TempoEstimator::level_candidates(const std::vector<float>& novelty,
                                                             const TempoBands& bands) const {
    if (novelty.size() < static_cast<std::size_t>(3 * 60.0 * fps_ / max_bpm_)) return {};
    const auto acf = novelty_acf(novelty, min_bpm_);
    const double base = strongest_under_prior(acf, min_bpm_, max_bpm_, true);
    if (base <= 0) return {};
    return candidates_from(novelty, acf, base, bands);
}

// The hand-made level rule, kept for the learned activation, whose peaks hold no
// subdivision evidence: odd ratios judged by subdivision (dance beats split in two, so
// eighths at T/2 should outweigh triplets at T/3), then the octave by comb strength under
// the prior.
double TempoEstimator::rule_choice(const std::vector<double>& acf, double best_bpm) const {
    auto lag_of = [&](double bpm) { return 60.0 * fps_ / bpm; };
    static const double kOddRatios[] = {1.0, 1.5, 2.0 / 3.0, 4.0 / 3.0, 0.75};
    double chosen = best_bpm, chosen_score = -std::numeric_limits<double>::infinity();
    for (double r : kOddRatios) {
        const double c = refine(acf, best_bpm * r, min_bpm_, max_bpm_);
        if (c <= 0) continue;
        const double T = lag_of(c);
        const double periodic = comb_at(acf, T, p_.comb_harmonics);
        if (periodic <= 0) continue;
        const double sub = acf_at(acf, T / 2) - acf_at(acf, T / 3);
        const double score =
            std::log(periodic) + std::log(prior(c)) + p_.subdivision_weight * sub;
        if (score > chosen_score) chosen_score = score, chosen = c;
    }
    const double base = chosen;
    double oct_score = comb_at(acf, lag_of(base), p_.comb_harmonics) * prior(base);
    for (double r : {2.0, 0.5}) {
        const double c = refine(acf, base * r, min_bpm_, max_bpm_);
        if (c <= 0) continue;
        const double s = comb_at(acf, lag_of(c), p_.comb_harmonics) * prior(c);
        if (s > oct_score) oct_score = s, chosen = c;
    }
    return chosen;
}

std::optional<TempoEstimate> TempoEstimator::global(const std::vector<float>& novelty,
                                                    std::optional<double> hold_bpm,
                                                    double hold_pct,
                                                    const TempoBands& bands) const {
    double lo = min_bpm_, hi = max_bpm_;
    if (hold_bpm) {
        lo = *hold_bpm / (1 + hold_pct / 100);
        hi = *hold_bpm * (1 + hold_pct / 100);
    }
    if (novelty.size() < static_cast<std::size_t>(3 * 60.0 * fps_ / hi)) return std::nullopt;
    const auto acf = novelty_acf(novelty, lo);
    auto lag_of = [&](double bpm) { return 60.0 * fps_ / bpm; };
    const double best_bpm = strongest_under_prior(acf, lo, hi, !hold_bpm);
    if (best_bpm <= 0) return std::nullopt;
    // A held tempo has one level, the given one.
    double chosen = best_bpm;
    std::vector<TempoLevel> levels;
    if (!hold_bpm && level_model_) {
        double best_score = -std::numeric_limits<double>::infinity();
        for (const auto& c : candidates_from(novelty, acf, best_bpm, bands)) {
            const double s = level_model_->score(c.features);
            levels.push_back({c.bpm, s});
            if (s > best_score) best_score = s, chosen = c.bpm;
        }
        double sum = 0;
        for (auto& l : levels) sum += l.probability = std::exp(l.probability - best_score);
        for (auto& l : levels) l.probability /= sum;
        std::stable_sort(levels.begin(), levels.end(), [](const TempoLevel& a, const TempoLevel& b) {
            return a.probability > b.probability;
        });
    } else if (!hold_bpm) {
        chosen = rule_choice(acf, best_bpm);
    }
    // Precise tempo: linear interpolation and every harmonic the autocorrelation holds, so
    // the reported BPM is not stuck on the 10 ms frame grid (the coarse search, which
    // takes the best neighbouring lag, also leans to the slow side of a peak).
    {
        double bs = -1, b = chosen;
        // Within the search range: a held tempo must not be refined out of its window.
        for (double x = std::max(lo, chosen / 1.02); x <= std::min(hi, chosen * 1.02); x *= 1.0005) {
            double sum = 0;
            int k = 1;
            for (; k * lag_of(x) < static_cast<double>(acf.size() - 1); ++k)
                sum += acf_linear(acf, k * lag_of(x));
            if (k > 1 && sum / (k - 1) > bs) bs = sum / (k - 1), b = x;
        }
        chosen = b;
    }
    TempoEstimate est;
    est.bpm = chosen;
    est.levels = std::move(levels);
    est.periodicity = acf_at(acf, lag_of(chosen));
    // A held tempo may be a double-time count of the music: its pulse is then at 2T.
    if (hold_bpm) est.periodicity = std::max(est.periodicity, acf_at(acf, 2 * lag_of(chosen)));
    // Confidence: how far the chosen period's autocorrelation stands above the typical
    // value over the tempo range.
    const double step = 1 + p_.grid_step_pct / 100;
    double mean = 0;
    int cnt = 0;
    for (double bpm = lo; bpm <= hi; bpm *= step) mean += acf_at(acf, lag_of(bpm)), ++cnt;
    mean = cnt ? mean / cnt : 0;
    est.confidence = std::clamp((est.periodicity - mean) / std::max(1e-9, 1.0 - mean), 0.0, 1.0);
    if (std::getenv("CHOREOSEG_AUDIO_DEBUG"))
        std::fprintf(stderr, "tempo: best %.2f chosen %.2f periodicity %.3f confidence %.3f\n",
                     best_bpm, chosen, est.periodicity, est.confidence);
    return est;
}

std::vector<double> TempoEstimator::local_period(const std::vector<float>& novelty, double bpm,
                                                 std::optional<double> hold_pct) const {
    const std::size_t n = novelty.size();
    const double T0 = 60.0 * fps_ / bpm;
    if (n == 0) return {};
    double lo = bpm * std::pow(2.0, -p_.local_range_octaves),
           hi = bpm * std::pow(2.0, p_.local_range_octaves);
    if (hold_pct) {
        lo = bpm / (1 + *hold_pct / 100);
        hi = bpm * (1 + *hold_pct / 100);
    }
    lo = std::max(lo, min_bpm_ * 0.98);
    hi = std::min(hi, max_bpm_ * 1.02);
    std::vector<double> grid;
    const double step = 1 + p_.grid_step_pct / 100;
    for (double b = lo; b <= hi; b *= step) grid.push_back(b);
    if (grid.empty()) grid.push_back(bpm);
    const auto win = static_cast<std::size_t>(p_.local_window_s * fps_);
    const auto hop = static_cast<std::size_t>(p_.local_hop_s * fps_);
    if (n < win + hop || grid.size() < 2) return std::vector<double>(n, T0);

    const auto max_lag = static_cast<std::size_t>(60.0 * fps_ / lo * 2 + 2);
    std::vector<std::size_t> centres;
    std::vector<std::vector<double>> emis;
    for (std::size_t a = 0; a + win <= n; a += hop) {
        const auto acf = autocorrelation(novelty.data() + a, win, std::min(max_lag, win - 1));
        std::vector<double> e(grid.size());
        double mx = 1e-9;
        for (std::size_t i = 0; i < grid.size(); ++i) {
            e[i] = std::max(0.0, comb_at(acf, 60.0 * fps_ / grid[i], 2));
            mx = std::max(mx, e[i]);
        }
        const double held = std::clamp(comb_at(acf, T0, 2) / mx, 0.0, 1.0);
        for (std::size_t i = 0; i < grid.size(); ++i)
            if (std::abs(std::log2(grid[i] / bpm)) > p_.local_free_octaves) e[i] *= 1.0 - held;
        for (auto& v : e) v = std::log(0.05 + v / mx);  // floor: a weak window cannot veto
        emis.push_back(std::move(e));
        centres.push_back(a + win / 2);
    }
    // Viterbi over windows: small cost for drift, a fixed cost for a jump, a pull to the
    // global tempo so that quiet windows keep it.
    const std::size_t W = emis.size(), G = grid.size();
    std::vector<double> score(G), next(G);
    std::vector<std::vector<std::size_t>> back(W, std::vector<std::size_t>(G, 0));
    // The cost of each change j -> i depends on the grid alone: computed once, not per window.
    std::vector<double> change_cost(G * G);
    for (std::size_t i = 0; i < G; ++i)
        for (std::size_t j = 0; j < G; ++j) {
            const double pct = std::abs(std::log(grid[i] / grid[j])) * 100;
            change_cost[i * G + j] = pct <= p_.local_smooth_pct ? p_.local_change_cost_per_pct * pct
                                                                : p_.local_jump_cost;
        }
    for (std::size_t i = 0; i < G; ++i) score[i] = emis[0][i];
    for (std::size_t w = 1; w < W; ++w) {
        for (std::size_t i = 0; i < G; ++i) {
            double best = -1e300;
            std::size_t arg = i;
            const double* cost_to_i = &change_cost[i * G];
            for (std::size_t j = 0; j < G; ++j) {
                const double s = score[j] - cost_to_i[j];
                if (s > best) best = s, arg = j;
            }
            next[i] = best + emis[w][i];
            back[w][i] = arg;
        }
        score.swap(next);
    }
    std::vector<double> path(W);
    std::size_t cur =
        static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
    for (std::size_t w = W; w-- > 0;) {
        path[w] = grid[cur];
        cur = back[w][cur];
    }
    std::vector<double> period(n);
    for (std::size_t t = 0; t < n; ++t) {
        double b;
        if (t <= centres.front())
            b = path.front();
        else if (t >= centres.back())
            b = path.back();
        else {
            const std::size_t w = (t - centres.front()) / hop;
            const double f = static_cast<double>(t - centres[w]) / static_cast<double>(hop);
            b = path[w] * (1 - f) + path[std::min(w + 1, W - 1)] * f;
        }
        period[t] = 60.0 * fps_ / b;
    }
    return period;
}

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
#include "tempo_candidates.h"

#include <algorithm>
#include <cmath>

#include "novelty.h"
#include "tempo.h"

namespace choreoseg::audio {

double acf_at(const std::vector<double>& acf, double lag) {
    if (acf.empty() || lag < 0 || lag > static_cast<double>(acf.size() - 1)) return 0.0;
    const auto i = static_cast<std::size_t>(lag);
    return i + 1 < acf.size() ? std::max(acf[i], acf[i + 1]) : acf[i];
}

double comb_at(const std::vector<double>& acf, double lag, int harmonics) {
    double s = 0, w = 0;
    for (int k = 1; k <= harmonics; ++k) {
        const double l = lag * k;
        if (acf.empty() || l > static_cast<double>(acf.size() - 1)) break;
        s += acf_at(acf, l);
        w += 1;
    }
    return w > 0 ? s / w : 0.0;
}

std::vector<float> band_onsets(const OnsetFeatures& f, int first_band, int last_band, int window) {
    const std::size_t n = f.frames();
    std::vector<float> x(n, 0.0f);
    if (f.band_flux.size() < n * kBands) return x;
    for (std::size_t t = 0; t < n; ++t)
        for (int b = first_band; b <= last_band && b < kBands; ++b)
            x[t] += f.band_flux[t * kBands + static_cast<std::size_t>(b)];
    return detrend_rectify(x, window);
}

TempoEvidence::TempoEvidence(const std::vector<float>& novelty, std::vector<double> novelty_acf,
                             const std::vector<float>& low_band,
                             const std::vector<float>& high_band, double frame_rate_hz,
                             const TempoCandidateParams& p)
    : novelty_(novelty), acf_(std::move(novelty_acf)), fps_(frame_rate_hz), p_(p) {
    const std::size_t max_lag = acf_.empty() ? 0 : acf_.size() - 1;
    auto band_acf = [&](const std::vector<float>& x) {
        if (x.size() < 2) return acf_;
        return autocorrelation(x.data(), x.size(), std::min(max_lag, x.size() - 1));
    };
    low_acf_ = band_acf(low_band);
    high_acf_ = band_acf(high_band);
    // Onset rate: local maxima of the novelty above its mean.
    const std::size_t n = novelty_.size();
    double mean = 0;
    for (float v : novelty_) mean += v;
    mean = n ? mean / static_cast<double>(n) : 0;
    const auto half = static_cast<std::size_t>(std::max(1.0, p_.peak_half_window_s * fps_));
    std::size_t peaks = 0;
    for (std::size_t t = 0; t < n; ++t) {
        if (novelty_[t] <= mean) continue;
        const std::size_t a = t >= half ? t - half : 0, b = std::min(n - 1, t + half);
        bool is_max = true;
        for (std::size_t u = a; u <= b && is_max; ++u)
            is_max = novelty_[u] < novelty_[t] || (novelty_[u] == novelty_[t] && u >= t);
        peaks += is_max;
    }
    const double dur_s = static_cast<double>(n) / fps_;
    onsets_per_s_ = dur_s > 0 ? static_cast<double>(peaks) / dur_s : 0.0;
}

double TempoEvidence::beat_contrast(double T) const {
    const std::size_t n = novelty_.size();
    const auto win = static_cast<std::size_t>(p_.contrast_window_s * fps_);
    const auto hop = static_cast<std::size_t>(p_.contrast_hop_s * fps_);
    if (T < 2 || n == 0) return 0.0;
    const std::size_t w = std::min(win, n);
    const auto phases = static_cast<std::size_t>(T);
    double sum = 0;
    int windows = 0;
    std::vector<double> fold(phases);
    for (std::size_t a = 0; a + w <= n; a += std::max<std::size_t>(hop, 1)) {
        // Mean novelty at phase + k T within the window, for every whole-frame phase.
        for (std::size_t ph = 0; ph < phases; ++ph) {
            double s = 0;
            int c = 0;
            for (double x = static_cast<double>(ph); x < static_cast<double>(w); x += T, ++c)
                s += novelty_[a + static_cast<std::size_t>(x)];
            fold[ph] = c ? s / c : 0.0;
        }
        const auto best = static_cast<std::size_t>(std::max_element(fold.begin(), fold.end()) -
                                                   fold.begin());
        const auto off = static_cast<std::size_t>(std::fmod(static_cast<double>(best) + T / 2, T));
        sum += std::log((fold[best] + p_.contrast_floor) /
                        (fold[std::min(off, phases - 1)] + p_.contrast_floor));
        ++windows;
        if (a + w >= n) break;
    }
    return windows ? sum / windows : 0.0;
}

TempoFeatures TempoEvidence::features(double bpm, double prior_center_bpm,
                                      double prior_width_octaves) const {
    TempoFeatures x{};
    const double T = 60.0 * fps_ / bpm;
    auto set = [&](TempoFeature f, double v) { x[static_cast<std::size_t>(f)] = v; };
    set(TempoFeature::Comb, comb_at(acf_, T, p_.comb_harmonics));
    set(TempoFeature::AcfBeat, acf_at(acf_, T));
    set(TempoFeature::AcfHalf, acf_at(acf_, T / 2));
    set(TempoFeature::AcfThird, acf_at(acf_, T / 3));
    set(TempoFeature::AcfDouble, acf_at(acf_, 2 * T));
    set(TempoFeature::AcfTriple, acf_at(acf_, 3 * T));
    set(TempoFeature::LowComb, comb_at(low_acf_, T, p_.comb_harmonics));
    set(TempoFeature::HighComb, comb_at(high_acf_, T, p_.comb_harmonics));
    const double z = std::log2(bpm / prior_center_bpm) / prior_width_octaves;
    set(TempoFeature::TempoZ, z);
    set(TempoFeature::TempoZ2, z * z);
    const double per_beat = std::max(onsets_per_s_, p_.min_onsets_per_s) * 60.0 / bpm;
    set(TempoFeature::OnsetsPerBeatSq, std::pow(std::log2(per_beat), 2));
    set(TempoFeature::BeatContrast, beat_contrast(T));
    auto get = [&](TempoFeature f) { return x[static_cast<std::size_t>(f)]; };
    set(TempoFeature::TempoZxComb, z * get(TempoFeature::Comb));
    set(TempoFeature::TempoZxLowComb, z * get(TempoFeature::LowComb));
    set(TempoFeature::TempoZxHighComb, z * get(TempoFeature::HighComb));
    set(TempoFeature::TempoZxBeatContrast, z * get(TempoFeature::BeatContrast));
    return x;
}

}  // namespace choreoseg::audio

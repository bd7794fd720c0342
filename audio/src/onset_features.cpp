// SPDX-License-Identifier: GPL-3.0-or-later
#include "onset_features.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace choreoseg::audio {

namespace {

// log(x) for x >= 1 to ~1e-4: the flux only compares log magnitudes, and libm's log1pf
// was a fifth of the whole run time.
inline float fast_log(float x) {
    const auto bits = std::bit_cast<std::uint32_t>(x);
    const float mant = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3f000000u);
    const float y = static_cast<float>(bits) * 1.1920928955078125e-7f;
    return (y - 124.22551499f - 1.498030302f * mant - 1.72587999f / (0.3520887068f + mant)) *
           0.69314718f;
}

// out[k] = sqrt(in[k]). SSE's sqrtps where the target has it: libm's sqrt keeps a loop scalar,
// as it must set errno for a negative input (a power never is); the result is the same IEEE one.
void sqrt_each(const float* in, float* out, std::size_t n) {
    std::size_t k = 0;
#if defined(__SSE2__)
    for (; k + 4 <= n; k += 4) _mm_storeu_ps(out + k, _mm_sqrt_ps(_mm_loadu_ps(in + k)));
#endif
    for (; k < n; ++k) out[k] = std::sqrt(in[k]);
}
}  // namespace

OnsetAnalyzer::OnsetAnalyzer(const OnsetParams& params)
    : params_(params),
      // Unit-sine gain: log_gain then means a dB range.
      spectrum_(params.frame_samples, params.hop_samples, FrameSpectrum::Gain::UnitSine),
      bass_(params.sample_rate_hz) {
    const int n = params_.frame_samples;
    const int bins = n / 2 + 1;
    history_.assign(static_cast<std::size_t>(std::max(1, params_.flux_lag_frames)),
                    std::vector<float>(static_cast<std::size_t>(bins), 0.0f));
    logmag_.resize(static_cast<std::size_t>(bins));
    maxf_.resize(static_cast<std::size_t>(bins));
    const double bin_hz = static_cast<double>(params_.sample_rate_hz) / n;
    bin_band_.assign(static_cast<std::size_t>(bins), -1);
    bin_chroma_.assign(static_cast<std::size_t>(bins), -1);
    for (int k = 1; k < bins; ++k) {
        const double f = k * bin_hz;
        if (f >= params_.low_band_lo_hz) {
            for (int b = 0; b < kBands; ++b)
                if (f < kBandEdgesHz[static_cast<std::size_t>(b)]) {
                    bin_band_[static_cast<std::size_t>(k)] = b;
                    break;
                }
        }
        if (f >= params_.chroma_lo_hz && f <= params_.chroma_hi_hz) {
            const long pc = std::lround(12.0 * std::log2(f / 440.0));
            bin_chroma_[static_cast<std::size_t>(k)] = static_cast<int>(((pc % 12) + 12) % 12);
        }
    }
    const auto bins_u = static_cast<std::size_t>(bins);
    const auto low_lo_bin = static_cast<long>(std::ceil(params_.low_band_lo_hz / bin_hz));
    const auto low_hi_bin = static_cast<long>(std::floor(params_.low_band_hi_hz / bin_hz));
    low_first_ = static_cast<std::size_t>(std::clamp(low_lo_bin, 0L, static_cast<long>(bins)));
    low_end_ =
        std::max(low_first_,
                 static_cast<std::size_t>(std::clamp(low_hi_bin + 1, 0L, static_cast<long>(bins))));
    // The bins of band b are [band_first_[b], band_first_[b + 1]): bin_band_ never decreases.
    std::size_t band_end = 0;
    for (std::size_t k = 0; k < bins_u; ++k)
        if (bin_band_[k] >= 0) band_end = k + 1;
    band_first_.assign(kBands + 1, band_end);
    for (int b = 0; b < kBands; ++b)
        for (std::size_t k = 0; k < band_end; ++k)
            if (bin_band_[k] >= b) {
                band_first_[static_cast<std::size_t>(b)] = k;
                break;
            }
    chroma_first_ = bins_u;
    chroma_end_ = 0;
    for (std::size_t k = 0; k < bins_u; ++k)
        if (bin_chroma_[k] >= 0) chroma_first_ = std::min(chroma_first_, k), chroma_end_ = k + 1;
    power_.resize(bins_u);
    out_.frame_rate_hz = static_cast<double>(params_.sample_rate_hz) / params_.hop_samples;
}

void OnsetAnalyzer::push(const float* samples, std::size_t n) {
    bass_.push(samples, n);
    for (std::size_t i = 0; i < n; ++i)
        if (spectrum_.push(samples[i])) process_frame();
}

OnsetFeatures OnsetAnalyzer::finish() {
    // Pad with zeros so the last real samples are centred in some frame.
    const std::vector<float> pad(static_cast<std::size_t>(params_.frame_samples / 2), 0.0f);
    push(pad.data(), pad.size());
    out_.bass = bass_.finish();
    return std::move(out_);
}

void OnsetAnalyzer::process_frame() {
    if (listener_) listener_(spectrum_);
    // One pass per quantity: the elementwise ones vectorise, and every sum adds the same bins
    // in the same order as a single loop would, so the features are the same to the bit.
    const std::size_t bins = spectrum_.bins();
    for (std::size_t k = 0; k < bins; ++k) power_[k] = spectrum_.power(k);
    float low = 0;
    for (std::size_t k = low_first_; k < low_end_; ++k) low += power_[k];
    std::array<float, 12> chroma{};
    for (std::size_t k = chroma_first_; k < chroma_end_; ++k)
        if (bin_chroma_[k] >= 0) chroma[static_cast<std::size_t>(bin_chroma_[k])] += power_[k];
    const auto g = static_cast<float>(params_.log_gain);
    sqrt_each(power_.data(), logmag_.data(), bins);
    for (std::size_t k = 0; k < bins; ++k) logmag_[k] = fast_log(1.0f + g * logmag_[k]);
    auto& prev = history_[history_pos_];
    // Max over neighbouring bins of the earlier frame (radius freq_max_filter_bins / 2).
    const auto r = static_cast<std::size_t>(params_.freq_max_filter_bins / 2);
    const auto window_max = [&](std::size_t k) {
        const std::size_t a = k >= r ? k - r : 0;
        const std::size_t b = std::min(bins - 1, k + r);
        float m = prev[a];
        for (std::size_t j = a + 1; j <= b; ++j) m = std::max(m, prev[j]);
        return m;
    };
    if (r == 1 && bins >= 3) {
        // The default radius, unrolled so the inner bins vectorise: the same max, same order.
        maxf_[0] = window_max(0);
        for (std::size_t k = 1; k + 1 < bins; ++k)
            maxf_[k] = std::max(std::max(prev[k - 1], prev[k]), prev[k + 1]);
        maxf_[bins - 1] = window_max(bins - 1);
    } else {
        for (std::size_t k = 0; k < bins; ++k) maxf_[k] = window_max(k);
    }
    // Each band is a run of consecutive bins; adding 0 for a fall leaves a positive sum as it
    // was. The frame energy adds up in the same pass: two independent sums side by side.
    float energy = 0;
    for (std::size_t k = 0; k < band_first_.front(); ++k) energy += power_[k];
    std::array<float, kBands> flux{};
    for (int b = 0; b < kBands; ++b) {
        float sum = 0;
        for (std::size_t k = band_first_[static_cast<std::size_t>(b)];
             k < band_first_[static_cast<std::size_t>(b) + 1]; ++k) {
            energy += power_[k];
            const float diff = logmag_[k] - maxf_[k];
            sum += diff > 0 ? diff : 0.0f;
        }
        flux[static_cast<std::size_t>(b)] = sum;
    }
    for (std::size_t k = band_first_.back(); k < bins; ++k) energy += power_[k];
    std::copy(logmag_.begin(), logmag_.end(), prev.begin());
    if (++history_pos_ == history_.size()) history_pos_ = 0;
    out_.band_flux.insert(out_.band_flux.end(), flux.begin(), flux.end());
    out_.low_energy.push_back(low);
    out_.frame_energy.push_back(energy);
    out_.chroma.insert(out_.chroma.end(), chroma.begin(), chroma.end());
}

}  // namespace choreoseg::audio

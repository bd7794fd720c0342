// SPDX-License-Identifier: GPL-3.0-or-later
#include "bass_chroma.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace choreoseg::audio {

BassChromaAnalyzer::BassChromaAnalyzer(int input_rate_hz, const BassChromaParams& params)
    : params_(params), spectrum_(params.frame_samples, params.hop_samples) {
    factor_ = static_cast<std::size_t>(std::max(1L, std::lround(input_rate_hz / params_.decimated_rate_hz)));
    const double sample_rate_hz = static_cast<double>(input_rate_hz) / static_cast<double>(factor_);
    if (factor_ > 1) {
        // Hann-windowed sinc, unit DC gain. Its delay ((taps-1)/2 input samples, 4 ms at
        // 16 kHz) is left in: it is a tenth of the 50 ms hop.
        const int m = params_.antialias_taps;
        const double fc = params_.antialias_cutoff_hz / input_rate_hz;
        taps_.resize(static_cast<std::size_t>(m));
        double sum = 0.0;
        for (int i = 0; i < m; ++i) {
            const double x = i - (m - 1) / 2.0;
            const double sinc = x == 0.0 ? 2 * fc : std::sin(2 * std::numbers::pi * fc * x) / (std::numbers::pi * x);
            const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / (m - 1));
            taps_[static_cast<std::size_t>(i)] = static_cast<float>(sinc * w);
            sum += sinc * w;
        }
        for (float& t : taps_) t = static_cast<float>(t / sum);
        history_.assign(2 * taps_.size(), 0.0f);
    }
    const int n = params_.frame_samples;
    const int bins = n / 2 + 1;
    const double bin_hz = static_cast<double>(sample_rate_hz) / n;
    bin_pc_.assign(static_cast<std::size_t>(bins), -1);
    for (int k = 1; k < bins; ++k) {
        const double f = k * bin_hz;
        if (f < params_.lo_hz || f > params_.hi_hz) continue;
        const long pc = std::lround(12.0 * std::log2(f / 440.0));
        bin_pc_[static_cast<std::size_t>(k)] = static_cast<int>(((pc % 12) + 12) % 12);
    }
    out_.frame_rate_hz = sample_rate_hz / params_.hop_samples;
}

void BassChromaAnalyzer::push(const float* samples, std::size_t n) {
    if (factor_ == 1) {
        for (std::size_t i = 0; i < n; ++i) push_decimated(samples[i]);
        return;
    }
    const std::size_t m = taps_.size();
    for (std::size_t i = 0; i < n; ++i) {
        // Each sample is stored twice, m apart, so the newest m always lie contiguous.
        history_[history_pos_] = history_[history_pos_ + m] = samples[i];
        if (++history_pos_ == m) history_pos_ = 0;  // no division: this runs per input sample
        if (++phase_ < factor_) continue;
        phase_ = 0;
        const float* x = history_.data() + history_pos_;  // oldest first
        float acc = 0.0f;
        for (std::size_t k = 0; k < m; ++k) acc += taps_[k] * x[k];
        push_decimated(acc);
    }
}

void BassChromaAnalyzer::push_decimated(float v) {
    if (spectrum_.push(v)) process_frame();
}

BassChroma BassChromaAnalyzer::finish() {
    // The filter's delay plus half a frame of zeros: the last frames are centred as the first.
    const std::size_t pad = (taps_.size() / 2) + static_cast<std::size_t>(params_.frame_samples / 2) * factor_;
    const std::vector<float> zeros(pad, 0.0f);
    push(zeros.data(), zeros.size());
    return std::move(out_);
}

void BassChromaAnalyzer::process_frame() {
    float c[12] = {};
    for (std::size_t k = 0; k < bin_pc_.size(); ++k)
        if (bin_pc_[k] >= 0) c[static_cast<std::size_t>(bin_pc_[k])] += spectrum_.power(k);
    out_.chroma.insert(out_.chroma.end(), c, c + 12);
}

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
#include "bass_chroma.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace choreoseg::audio {

namespace {
// Decimated outputs computed side by side (eight sums in flight hide the adder's latency).
constexpr std::size_t kFirOutputsAtOnce = 8;
}  // namespace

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
        window_.assign(taps_.size() - 1, 0.0f);  // the filter starts on silence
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
    // window_ holds the m - 1 samples before this block, then the block: the FIR output at
    // window_[e] reads window_[e - m + 1 .. e], oldest first.
    const std::size_t m = taps_.size();
    window_.insert(window_.end(), samples, samples + n);
    std::size_t e = m - 1 + (factor_ - 1 - phase_);  // the first sample that completes a phase
    const std::size_t ends = window_.size() > e ? (window_.size() - 1 - e) / factor_ + 1 : 0;
    decimated_.resize(ends);
    // kFirOutputsAtOnce outputs side by side: independent sums the CPU adds in parallel. Each
    // adds its products in tap order, as one output at a time would, so every value is the
    // same to the bit.
    std::size_t j = 0;
    for (; j + kFirOutputsAtOnce <= ends; j += kFirOutputsAtOnce) {
        std::array<float, kFirOutputsAtOnce> acc{};
        std::array<const float*, kFirOutputsAtOnce> x{};
        for (std::size_t q = 0; q < kFirOutputsAtOnce; ++q)
            x[q] = window_.data() + e + (j + q) * factor_ + 1 - m;
        for (std::size_t k = 0; k < m; ++k)
            for (std::size_t q = 0; q < kFirOutputsAtOnce; ++q) acc[q] += taps_[k] * x[q][k];
        std::copy(acc.begin(), acc.end(), decimated_.begin() + static_cast<long>(j));
    }
    for (; j < ends; ++j) {
        const float* x = window_.data() + e + j * factor_ + 1 - m;
        float acc = 0.0f;
        for (std::size_t k = 0; k < m; ++k) acc += taps_[k] * x[k];
        decimated_[j] = acc;
    }
    phase_ = (phase_ + n) % factor_;
    window_.erase(window_.begin(), window_.end() - static_cast<long>(m - 1));
    for (float v : decimated_) push_decimated(v);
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

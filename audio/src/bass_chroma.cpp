// SPDX-License-Identifier: GPL-3.0-or-later
#include "bass_chroma.h"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>

#include "onset_features.h"

namespace choreoseg::audio {

BassChromaAnalyzer::BassChromaAnalyzer(int sample_rate_hz, const BassChromaParams& params)
    : params_(params) {
    const int n = params_.frame_samples;
    const int bins = n / 2 + 1;
    ring_.assign(static_cast<std::size_t>(n), 0.0f);
    window_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        window_[static_cast<std::size_t>(i)] =
            static_cast<float>(0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n));
    const double bin_hz = static_cast<double>(sample_rate_hz) / n;
    bin_pc_.assign(static_cast<std::size_t>(bins), -1);
    for (int k = 1; k < bins; ++k) {
        const double f = k * bin_hz;
        if (f < params_.lo_hz || f > params_.hi_hz) continue;
        const long pc = std::lround(12.0 * std::log2(f / 440.0));
        bin_pc_[static_cast<std::size_t>(k)] = static_cast<int>(((pc % 12) + 12) % 12);
    }
    out_.frame_rate_hz = static_cast<double>(sample_rate_hz) / params_.hop_samples;
    fft_in_ = fftwf_alloc_real(static_cast<std::size_t>(n));
    fft_out_ = fftwf_alloc_complex(static_cast<std::size_t>(bins));
    const std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan_ = fftwf_plan_dft_r2c_1d(n, fft_in_, static_cast<fftwf_complex*>(fft_out_), FFTW_ESTIMATE);
    // Half a frame of leading zeros: frame k is centred on sample k * hop.
    pushed_ = static_cast<std::size_t>(n / 2);
}

BassChromaAnalyzer::~BassChromaAnalyzer() {
    const std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(plan_));
    fftwf_free(fft_in_);
    fftwf_free(fft_out_);
}

void BassChromaAnalyzer::push(const float* samples, std::size_t n) {
    const auto fs = static_cast<std::size_t>(params_.frame_samples);
    const auto hop = static_cast<std::size_t>(params_.hop_samples);
    for (std::size_t i = 0; i < n; ++i) {
        ring_[pushed_ % fs] = samples[i];
        ++pushed_;
        if (pushed_ >= fs && (pushed_ - fs) % hop == 0) process_frame();
    }
}

BassChroma BassChromaAnalyzer::finish() {
    const std::vector<float> pad(static_cast<std::size_t>(params_.frame_samples / 2), 0.0f);
    push(pad.data(), pad.size());
    return std::move(out_);
}

void BassChromaAnalyzer::process_frame() {
    const auto fs = static_cast<std::size_t>(params_.frame_samples);
    const std::size_t start = pushed_ % fs;
    const std::size_t first = fs - start;
    for (std::size_t i = 0; i < first; ++i) fft_in_[i] = ring_[start + i] * window_[i];
    for (std::size_t i = first; i < fs; ++i) fft_in_[i] = ring_[i - first] * window_[i];
    fftwf_execute(static_cast<fftwf_plan>(plan_));
    const auto* X = static_cast<const fftwf_complex*>(fft_out_);
    float c[12] = {};
    for (std::size_t k = 0; k < bin_pc_.size(); ++k)
        if (bin_pc_[k] >= 0)
            c[static_cast<std::size_t>(bin_pc_[k])] += X[k][0] * X[k][0] + X[k][1] * X[k][1];
    out_.chroma.insert(out_.chroma.end(), c, c + 12);
}

}  // namespace choreoseg::audio

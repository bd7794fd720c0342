// SPDX-License-Identifier: GPL-3.0-or-later
#include "frame_spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <numbers>

namespace choreoseg::audio {

std::mutex& fftw_planner_mutex() {
    static std::mutex m;
    return m;
}

FrameSpectrum::FrameSpectrum(int frame_samples, int hop_samples, Gain gain)
    : ring_(static_cast<std::size_t>(frame_samples), 0.0f),
      window_(static_cast<std::size_t>(frame_samples)),
      hop_(static_cast<std::size_t>(hop_samples)),
      // The stream starts with frame_samples / 2 zeros already in the ring, so frame 0
      // completes after the other half and each later frame one hop after the last.
      write_(static_cast<std::size_t>(frame_samples / 2) % static_cast<std::size_t>(frame_samples)),
      until_frame_(static_cast<std::size_t>(frame_samples - frame_samples / 2)),
      bins_(static_cast<std::size_t>(frame_samples / 2 + 1)) {
    const int n = frame_samples;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double w = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n);
        window_[static_cast<std::size_t>(i)] = static_cast<float>(w);
        sum += w;
    }
    if (gain == Gain::UnitSine)
        for (float& w : window_) w = static_cast<float>(w * 2.0 / sum);
    in_ = fftwf_alloc_real(static_cast<std::size_t>(n));
    out_ = reinterpret_cast<float*>(fftwf_alloc_complex(bins_));
    const std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan_ = fftwf_plan_dft_r2c_1d(n, in_, reinterpret_cast<fftwf_complex*>(out_), FFTW_ESTIMATE);
}

FrameSpectrum::~FrameSpectrum() {
    const std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(plan_));
    fftwf_free(in_);
    fftwf_free(out_);
}

void FrameSpectrum::transform() {
    const std::size_t fs = ring_.size();
    const std::size_t start = write_;      // oldest sample in the ring
    const std::size_t first = fs - start;  // samples from `start` to the ring's end
    for (std::size_t i = 0; i < first; ++i) in_[i] = ring_[start + i] * window_[i];
    for (std::size_t i = first; i < fs; ++i) in_[i] = ring_[i - first] * window_[i];
    fftwf_execute(static_cast<fftwf_plan>(plan_));
}

}  // namespace choreoseg::audio

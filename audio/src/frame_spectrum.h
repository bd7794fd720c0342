// SPDX-License-Identifier: GPL-3.0-or-later
// Short-time power spectra of a sample stream: the last frame of samples in a ring, a Hann
// window, FFTW's real transform. The onset features and the bass chroma both read music this
// way, at different rates and frame sizes.
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

namespace choreoseg::audio {

// FFTW's planner is not thread-safe (`batch` analyses songs on several threads); every plan
// creation or destruction holds this.
std::mutex& fftw_planner_mutex();

class FrameSpectrum {
  public:
    enum class Gain {
        Unit,      // the plain Hann window
        UnitSine,  // scaled so a full-scale sine has magnitude ~1 in its bin
    };

    // frame_samples >= 2, hop_samples >= 1. The stream starts with half a frame of zeros, so
    // frame k is centred on sample k * hop_samples.
    FrameSpectrum(int frame_samples, int hop_samples, Gain gain = Gain::Unit);
    ~FrameSpectrum();
    FrameSpectrum(const FrameSpectrum&) = delete;
    FrameSpectrum& operator=(const FrameSpectrum&) = delete;

    // Adds one sample; true when it completes a frame, whose spectrum power() then reads.
    // Inline and free of divisions: it runs for every sample of the song.
    bool push(float sample) {
        ring_[write_] = sample;
        if (++write_ == ring_.size()) write_ = 0;
        if (--until_frame_ != 0) return false;
        until_frame_ = hop_;
        transform();
        return true;
    }
    std::size_t bins() const { return bins_; }  // frame_samples / 2 + 1
    // |X_bin|^2 of the last frame.
    float power(std::size_t bin) const {
        const float re = out_[2 * bin], im = out_[2 * bin + 1];
        return re * re + im * im;
    }

  private:
    void transform();  // windows the ring (oldest sample first) and runs the FFT

    std::vector<float> ring_;  // the last frame_samples samples
    std::vector<float> window_;
    std::size_t hop_ = 1;
    std::size_t write_ = 0;        // next ring slot, which holds the oldest sample
    std::size_t until_frame_ = 0;  // samples still to push before the next frame completes
    std::size_t bins_ = 0;
    float* in_ = nullptr;
    float* out_ = nullptr;  // fftwf_complex[bins_], as interleaved floats
    void* plan_ = nullptr;  // fftwf_plan
};

}  // namespace choreoseg::audio

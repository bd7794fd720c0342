// SPDX-License-Identifier: GPL-3.0-or-later
// Frame-level features of the analysis-rate signal: multi-band log spectral flux, linear
// low-band energy (kicks), frame energy and chroma. Computed on the fly from streamed samples.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "bass_chroma.h"
#include "frame_spectrum.h"

namespace choreoseg::audio {

struct OnsetParams {
    int sample_rate_hz = 16000;  // analysis rate: keeps everything up to 8 kHz (hi-hats), cheap
    int hop_samples = 160;       // 100 frames/s at 16 kHz: 10 ms beat resolution
    int frame_samples = 1024;    // 64 ms: 15.6 Hz bins resolve the 20-120 Hz kick band
    double log_gain = 1000.0;    // log(1 + gain*|X|) with |X| in full-scale units: ~60 dB range
    int flux_lag_frames = 2;     // compare with 20 ms earlier: onsets rise over more than one hop
    int freq_max_filter_bins =
        3;  // max over neighbouring bins before the difference: ignores vibrato
    double low_band_lo_hz =
        20.0;  // kick / bass band, where the beat sits (see beat-tracking notes)
    double low_band_hi_hz = 120.0;
    double chroma_lo_hz = 110.0;   // below this the 15.6 Hz bins are wider than a semitone
    double chroma_hi_hz = 2000.0;  // above this harmonics blur the pitch classes
};

// Upper edges of the flux bands in Hz (the first starts at low_band_lo_hz); the low bands
// carry kick and bass, the top ones hi-hat and snare noise.
inline constexpr std::array<double, 7> kBandEdgesHz = {120, 250, 500, 1000, 2000, 4000, 8000};
inline constexpr int kBands = static_cast<int>(kBandEdgesHz.size());

struct OnsetFeatures {
    double frame_rate_hz = 100.0;
    std::vector<float> band_flux;     // frames x kBands, rectified log-magnitude increase per band
    std::vector<float> low_energy;    // linear energy 20-120 Hz per frame
    std::vector<float> frame_energy;  // linear energy of the whole frame (mean square)
    std::vector<float> chroma;        // frames x 12, linear energy per pitch class
    BassChroma bass;                  // 40-260 Hz chroma from a 512 ms window, 20 frames/s
    std::size_t frames() const { return low_energy.size(); }
};

class OnsetAnalyzer {
  public:
    explicit OnsetAnalyzer(const OnsetParams& params = {});

    void push(const float* samples, std::size_t n);
    // Flushes the tail (zero padding) and hands over the features.
    OnsetFeatures finish();
    const OnsetParams& params() const { return params_; }
    // Called with every frame's spectrum (the padded tail's too), so another analysis of the
    // same frames (the learned activation's filterbank) needs no transform of its own.
    void on_frame(std::function<void(const FrameSpectrum&)> listener) { listener_ = std::move(listener); }

  private:
    void process_frame();

    OnsetParams params_;
    FrameSpectrum spectrum_;
    std::vector<std::vector<float>> history_;  // log magnitudes of the last flux_lag_frames frames
    std::size_t history_pos_ = 0;
    std::vector<float> power_, logmag_, maxf_;
    std::vector<int> bin_band_, bin_chroma_;
    // kBands + 1 edges: band b is the bins [band_first_[b], band_first_[b + 1]).
    std::vector<std::size_t> band_first_;
    std::size_t low_first_ = 0, low_end_ = 0;        // the low band's bins [first, end)
    std::size_t chroma_first_ = 0, chroma_end_ = 0;  // bins with a pitch class lie in [first, end)
    BassChromaAnalyzer bass_;
    std::function<void(const FrameSpectrum&)> listener_;
    OnsetFeatures out_;
};

}  // namespace choreoseg::audio

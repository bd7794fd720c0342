// SPDX-License-Identifier: GPL-3.0-or-later
// The learned beat activation's input: a log-magnitude mel filterbank spectrogram at 100
// frames/s, computed on the fly from the analysis-rate stream. The training tool dumps these
// exact values, so the network never sees features the shipped binary would not compute.
#pragma once

#include <cstddef>
#include <vector>

#include "frame_spectrum.h"

namespace choreoseg::audio {

struct LogFilterbankParams {
    int sample_rate_hz = 16000;  // the analysis rate every tracker decodes to
    int hop_samples = 160;       // 100 frames/s: the beat trackers' 10 ms resolution
    int frame_samples = 1024;    // 64 ms Hann: 15.6 Hz bins still separate kick from bass
    int bands = 64;              // mel bands: ~2 FFT bins for the lowest, so none is empty
    double lo_hz = 30.0;         // below 30 Hz is rumble, not kick
    double hi_hz = 8000.0;       // the analysis Nyquist
    double log_gain = 1000.0;    // log(1 + gain*|X|), |X| = 1 for a full-scale sine: ~60 dB
};

// Frames x bands, row-major, frame k centred on sample k * hop_samples.
struct Spectrogram {
    int bands = 0;
    double frame_rate_hz = 100.0;
    std::vector<float> values;
    std::size_t frames() const {
        return bands > 0 ? values.size() / static_cast<std::size_t>(bands) : 0;
    }
};

class LogFilterbank {
  public:
    explicit LogFilterbank(const LogFilterbankParams& params = {});

    void push(const float* samples, std::size_t n);
    // Flushes the tail (zero padding, as the onset features do) and hands over the frames.
    Spectrogram finish();

    // The other way in: one frame's spectrum computed elsewhere with the same frame, hop and
    // gain (shares_frames_with), e.g. the onset features' own, so a stream is transformed
    // once. take() then hands over the frames without padding (the source padded already).
    void add_frame(const FrameSpectrum& s);
    Spectrogram take();
    bool shares_frames_with(int frame_samples, int hop_samples, int sample_rate_hz) const {
        return frame_samples == params_.frame_samples && hop_samples == params_.hop_samples &&
               sample_rate_hz == params_.sample_rate_hz;
    }
    const LogFilterbankParams& params() const { return params_; }

  private:
    struct Tap {
        int bin;
        int band;
        float weight;
    };
    LogFilterbankParams params_;
    FrameSpectrum spectrum_;
    std::vector<Tap> taps_;  // triangular mel filters as a sparse (bin, band, weight) list
    std::vector<float> acc_;
    Spectrogram out_;
};

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
// Low-frequency chroma from a long FFT window: the bass line's pitch class, which marks
// chord changes (and so bar lines). The 64 ms onset frames have 15.6 Hz bins, wider than a
// semitone below ~260 Hz, so bass notes need their own, longer analysis.
#pragma once

#include <cstddef>
#include <vector>

#include "frame_spectrum.h"

namespace choreoseg::audio {

struct BassChromaParams {
    int frame_samples = 512;  // 512 ms at 1 kHz: 1.95 Hz bins resolve semitones from ~33 Hz
    int hop_samples = 50;     // 50 ms at 1 kHz: a beat (>= 250 ms) always has a frame near its middle
    double lo_hz = 40.0;      // E1 region: the lowest bass notes in pop and dance music
    double hi_hz = 260.0;     // up to C4: above this the main chroma (110-2000 Hz) covers it
    // The bass is analysed at about this rate (the input rate divided by a whole factor):
    // nothing above hi_hz is needed, and a 16x smaller FFT makes the cue nearly free.
    double decimated_rate_hz = 1000.0;
    // Anti-alias low-pass before decimating: passes the bass band, and by the frequency that
    // would fold onto hi_hz (rate - hi_hz = 740 Hz) a 129-tap Hann sinc is down > 40 dB.
    double antialias_cutoff_hz = 330.0;
    int antialias_taps = 129;
};

struct BassChroma {
    double frame_rate_hz = 20.0;
    std::vector<float> chroma;  // frames x 12, linear energy per pitch class; frame k is
                                // centred on sample k * hop_samples
    std::size_t frames() const { return chroma.size() / 12; }
};

class BassChromaAnalyzer {
  public:
    BassChromaAnalyzer(int sample_rate_hz, const BassChromaParams& params = {});

    // Samples at the input rate.
    void push(const float* samples, std::size_t n);
    BassChroma finish();

  private:
    void push_decimated(float v);
    void process_frame();

    BassChromaParams params_;
    // Decimation: a polyphase-free FIR evaluated only at every factor_-th input sample.
    std::size_t factor_ = 1;
    std::vector<float> taps_;
    std::vector<float> window_;     // the last taps_.size() - 1 input samples, then a new block
    std::vector<float> decimated_;  // the block's FIR outputs
    std::size_t phase_ = 0;         // input samples since the last output, mod factor_
    FrameSpectrum spectrum_;   // of the decimated samples
    std::vector<int> bin_pc_;  // pitch class per FFT bin, -1 outside [lo_hz, hi_hz]
    BassChroma out_;
};

}  // namespace choreoseg::audio

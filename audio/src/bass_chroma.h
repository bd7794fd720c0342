// SPDX-License-Identifier: GPL-3.0-or-later
// Low-frequency chroma from a long FFT window: the bass line's pitch class, which marks
// chord changes (and so bar lines). The 64 ms onset frames have 15.6 Hz bins, wider than a
// semitone below ~260 Hz, so bass notes need their own, longer analysis.
#pragma once

#include <cstddef>
#include <vector>

namespace choreoseg::audio {

struct BassChromaParams {
    int frame_samples = 8192;  // 512 ms at 16 kHz: 1.95 Hz bins resolve semitones from ~33 Hz
    int hop_samples = 800;     // 50 ms: a beat (>= 250 ms) always has a frame near its middle
    double lo_hz = 40.0;       // E1 region: the lowest bass notes in pop and dance music
    double hi_hz = 260.0;      // up to C4: above this the main chroma (110-2000 Hz) covers it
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
    ~BassChromaAnalyzer();
    BassChromaAnalyzer(const BassChromaAnalyzer&) = delete;
    BassChromaAnalyzer& operator=(const BassChromaAnalyzer&) = delete;

    void push(const float* samples, std::size_t n);
    BassChroma finish();

  private:
    void process_frame();

    BassChromaParams params_;
    std::vector<float> ring_;
    std::size_t pushed_ = 0;
    std::vector<float> window_;
    std::vector<int> bin_pc_;  // pitch class per FFT bin, -1 outside [lo_hz, hi_hz]
    float* fft_in_ = nullptr;
    void* fft_out_ = nullptr;  // fftwf_complex*
    void* plan_ = nullptr;     // fftwf_plan
    BassChroma out_;
};

}  // namespace choreoseg::audio

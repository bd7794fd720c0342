// SPDX-License-Identifier: GPL-3.0-or-later
// Streaming decode: file -> mono -> one analysis rate, block by block, so memory stays bounded.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "choreoseg/audio/analyze.h"

namespace choreoseg::audio {

struct DecodeParams {
    // Frames read from the file per call: 8192 frames keep a 6-channel block under 200 kB.
    std::size_t block_frames = 8192;
    // With an envelope to fill: one peak per this many seconds of the file (PeakEnvelope);
    // the caller that asks for one sets it (AnalysisOptions::envelope_step_s).
    double envelope_step_s = 0.0;
};

extern const int kMinRateHz, kMaxRateHz;  // sample rates accepted from files and callers

// Receives consecutive blocks of mono samples at the target rate.
using SampleSink = std::function<void(const float* samples, std::size_t n)>;

// Anti-alias low-pass for downsampling: a cascade of Butterworth biquads (RBJ form).
class ButterworthLowpass {
  public:
    ButterworthLowpass(double cutoff_hz, double rate_hz, int order);
    void process(float* x, std::size_t n);

  private:
    struct Biquad {
        double b0, b1, b2, a1, a2, z1 = 0, z2 = 0;
    };
    std::vector<Biquad> stages_;
    std::vector<double> filtered_;  // a block's output before its conversion to float
};

struct ResampleParams {
    // Downsampling keeps everything below this fraction of the target rate (0.45 x 16 kHz =
    // 7.2 kHz: hi-hat energy stays, aliasing is gone).
    double cutoff_fraction = 0.45;
    int lowpass_order =
        8;  // 48 dB/octave: the fold-over at 8.8 kHz is down ~20 dB, above 12 kHz > 50 dB
};

// Converts a mono stream from one rate to another, chunk by chunk. libsamplerate's sinc
// converters cost ~0.4 s per minute of 44.1 kHz audio (over the whole speed budget), so a
// Butterworth low-pass followed by libsamplerate's linear converter does it: once the band
// above the new Nyquist is gone, linear interpolation of a 6x oversampled signal is exact
// to well under the analysis' 10 ms frame.
class StreamResampler {
  public:
    StreamResampler(int from_rate_hz, int to_rate_hz, const ResampleParams& p = {});
    ~StreamResampler();
    StreamResampler(const StreamResampler&) = delete;
    StreamResampler& operator=(const StreamResampler&) = delete;
    void push(const float* in, std::size_t n, const SampleSink& sink);
    void finish(const SampleSink& sink);

  private:
    void run(const float* in, std::size_t n, bool last, const SampleSink& sink);
    void* state_ = nullptr;  // SRC_STATE*
    double ratio_ = 1.0;
    bool passthrough_ = false;
    std::vector<float> out_, filtered_;
    std::vector<ButterworthLowpass> lowpass_;  // empty unless downsampling
};

// Decodes `path`, mixes channels to mono and resamples to `target_rate_hz`, calling `sink`
// per block. Throws DecodeError naming the path. Non-fatal findings go to `warnings`. With
// `envelope`, the peak envelope of the same samples (params.envelope_step_s) is filled too.
// While libsndfile reads, the process's stderr is muted (its MP3 decoder prints notes there).
AudioInfo decode_file(const std::string& path, int target_rate_hz, const SampleSink& sink,
                      std::vector<std::string>& warnings, const DecodeParams& params = {},
                      PeakEnvelope* envelope = nullptr);

// The same from an encoded file held in memory (`name` stands in for the path in messages).
AudioInfo decode_memory(const void* data, std::size_t size, const std::string& name,
                        int target_rate_hz, const SampleSink& sink,
                        std::vector<std::string>& warnings, const DecodeParams& params = {},
                        PeakEnvelope* envelope = nullptr);

}  // namespace choreoseg::audio

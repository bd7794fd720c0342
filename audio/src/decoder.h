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
};

// Receives consecutive blocks of mono samples at the target rate.
using SampleSink = std::function<void(const float* samples, std::size_t n)>;

// Converts a mono stream from one rate to another, chunk by chunk (libsamplerate, sinc).
class StreamResampler {
public:
    StreamResampler(int from_rate_hz, int to_rate_hz);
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
    std::vector<float> out_;
};

// Decodes `path`, mixes channels to mono and resamples to `target_rate_hz`, calling `sink`
// per block. Throws DecodeError naming the path. Non-fatal findings go to `warnings`.
AudioInfo decode_file(const std::string& path, int target_rate_hz, const SampleSink& sink,
                      std::vector<std::string>& warnings, const DecodeParams& params = {});

}  // namespace choreoseg::audio

// SPDX-License-Identifier: GPL-3.0-or-later
#include "decoder.h"

#include <samplerate.h>
#include <sndfile.h>

#include <cmath>
#include <memory>

namespace choreoseg::audio {

namespace {
// SRC_SINC_FASTEST: band-limited (no aliasing of hi-hats into the analysis band) at a
// cost well under the 0.15 s budget for a minute of 44.1 kHz audio.
constexpr int kConverter = SRC_SINC_FASTEST;
constexpr std::size_t kResampleOutFrames = 16384;

struct SndfileCloser {
    void operator()(SNDFILE* f) const { sf_close(f); }
};
}  // namespace

StreamResampler::StreamResampler(int from_rate_hz, int to_rate_hz) {
    passthrough_ = from_rate_hz == to_rate_hz;
    ratio_ = static_cast<double>(to_rate_hz) / from_rate_hz;
    if (passthrough_) return;
    int err = 0;
    state_ = src_new(kConverter, 1, &err);
    if (!state_) throw std::runtime_error(std::string("resampler: ") + src_strerror(err));
    out_.resize(kResampleOutFrames);
}

StreamResampler::~StreamResampler() {
    if (state_) src_delete(static_cast<SRC_STATE*>(state_));
}

void StreamResampler::run(const float* in, std::size_t n, bool last, const SampleSink& sink) {
    SRC_DATA d{};
    d.src_ratio = ratio_;
    d.end_of_input = last ? 1 : 0;
    std::size_t used = 0;
    for (;;) {
        d.data_in = in + used;
        d.input_frames = static_cast<long>(n - used);
        d.data_out = out_.data();
        d.output_frames = static_cast<long>(out_.size());
        const int err = src_process(static_cast<SRC_STATE*>(state_), &d);
        if (err) throw std::runtime_error(std::string("resampler: ") + src_strerror(err));
        used += static_cast<std::size_t>(d.input_frames_used);
        if (d.output_frames_gen > 0) sink(out_.data(), static_cast<std::size_t>(d.output_frames_gen));
        if (used >= n && (!last || d.output_frames_gen == 0)) break;
    }
}

void StreamResampler::push(const float* in, std::size_t n, const SampleSink& sink) {
    if (passthrough_) {
        if (n) sink(in, n);
        return;
    }
    if (n) run(in, n, false, sink);
}

void StreamResampler::finish(const SampleSink& sink) {
    if (!passthrough_) run(nullptr, 0, true, sink);
}

AudioInfo decode_file(const std::string& path, int target_rate_hz, const SampleSink& sink,
                      std::vector<std::string>& warnings, const DecodeParams& params) {
    SF_INFO sfinfo{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &sfinfo));
    if (!file) throw DecodeError(path + ": cannot decode: " + sf_strerror(nullptr));
    AudioInfo info;
    info.path = path;
    info.sample_rate = sfinfo.samplerate;
    info.channels = sfinfo.channels;
    if (sfinfo.channels < 1 || sfinfo.samplerate < 1)
        throw DecodeError(path + ": invalid header (channels or sample rate is zero)");
    if (sfinfo.frames == 0) throw DecodeError(path + ": no audio samples (zero-length audio)");

    StreamResampler resampler(sfinfo.samplerate, target_rate_hz);
    const auto ch = static_cast<std::size_t>(sfinfo.channels);
    std::vector<float> interleaved(params.block_frames * ch);
    std::vector<float> mono(params.block_frames);
    sf_count_t total = 0;
    for (;;) {
        const sf_count_t got = sf_readf_float(file.get(), interleaved.data(),
                                              static_cast<sf_count_t>(params.block_frames));
        if (got <= 0) break;
        const auto n = static_cast<std::size_t>(got);
        const float scale = 1.0f / static_cast<float>(ch);
        for (std::size_t i = 0; i < n; ++i) {
            float s = 0;
            for (std::size_t c = 0; c < ch; ++c) s += interleaved[i * ch + c];
            if (!std::isfinite(s))
                throw DecodeError(path + ": sample " + std::to_string(total + static_cast<sf_count_t>(i)) +
                                  " is NaN or infinite");
            mono[i] = s * scale;
        }
        resampler.push(mono.data(), n, sink);
        total += got;
    }
    if (sf_error(file.get()) != SF_ERR_NO_ERROR && total == 0)
        throw DecodeError(path + ": cannot decode: " + sf_strerror(file.get()));
    if (total == 0) throw DecodeError(path + ": no audio samples could be decoded");
    if (sfinfo.frames > 0 && sfinfo.frames != SF_COUNT_MAX && total < sfinfo.frames)
        warnings.push_back(path + ": file is truncated: header declares " + std::to_string(sfinfo.frames) +
                           " frames, decoded " + std::to_string(total));
    resampler.finish(sink);
    info.duration_s = static_cast<double>(total) / sfinfo.samplerate;
    return info;
}

}  // namespace choreoseg::audio

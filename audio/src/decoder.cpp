// SPDX-License-Identifier: GPL-3.0-or-later
#include "decoder.h"

#include <samplerate.h>
#include <sndfile.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <memory>

namespace choreoseg::audio {

namespace {
// Linear interpolation after our own anti-alias filter: see StreamResampler in decoder.h.
constexpr int kConverter = SRC_LINEAR;
constexpr std::size_t kResampleOutFrames = 16384;

// libsndfile's MP3 decoder (mpg123) prints resync notes straight to stderr; our errors
// must stay one line, so stderr is muted while libsndfile reads and restored afterwards.
class StderrMute {
public:
    StderrMute() {
        saved_ = ::dup(STDERR_FILENO);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~StderrMute() {
        if (saved_ >= 0) {
            ::dup2(saved_, STDERR_FILENO);
            ::close(saved_);
        }
    }
    StderrMute(const StderrMute&) = delete;
    StderrMute& operator=(const StderrMute&) = delete;

private:
    int saved_ = -1;
};

struct SndfileCloser {
    void operator()(SNDFILE* f) const { sf_close(f); }
};
}  // namespace

ButterworthLowpass::ButterworthLowpass(double cutoff_hz, double rate_hz, int order) {
    const double w0 = 2 * M_PI * cutoff_hz / rate_hz;
    const double cw = std::cos(w0), sw = std::sin(w0);
    for (int k = 0; k < order / 2; ++k) {
        // Butterworth pole pair k as a biquad of quality q.
        const double q = 1.0 / (2.0 * std::sin((2 * k + 1) * M_PI / (2.0 * order)));
        const double alpha = sw / (2 * q);
        const double a0 = 1 + alpha;
        Biquad b{};
        b.b0 = (1 - cw) / 2 / a0;
        b.b1 = (1 - cw) / a0;
        b.b2 = (1 - cw) / 2 / a0;
        b.a1 = -2 * cw / a0;
        b.a2 = (1 - alpha) / a0;
        stages_.push_back(b);
    }
}

void ButterworthLowpass::process(float* x, std::size_t n) {
    // Sample-outer loop: the stages' recursions are independent chains that the CPU overlaps.
    // Transposed direct form II in double: stable at cutoffs far below the rate.
    for (std::size_t i = 0; i < n; ++i) {
        double v = x[i];
        for (auto& s : stages_) {
            const double out = s.b0 * v + s.z1;
            s.z1 = s.b1 * v - s.a1 * out + s.z2;
            s.z2 = s.b2 * v - s.a2 * out;
            v = out;
        }
        x[i] = static_cast<float>(v);
    }
}

StreamResampler::StreamResampler(int from_rate_hz, int to_rate_hz, const ResampleParams& p) {
    passthrough_ = from_rate_hz == to_rate_hz;
    ratio_ = static_cast<double>(to_rate_hz) / from_rate_hz;
    if (passthrough_) return;
    if (to_rate_hz < from_rate_hz)
        lowpass_.emplace_back(p.cutoff_fraction * to_rate_hz, static_cast<double>(from_rate_hz), p.lowpass_order);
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
    if (!n) return;
    if (!lowpass_.empty()) {
        filtered_.assign(in, in + n);
        lowpass_.front().process(filtered_.data(), n);
        in = filtered_.data();
    }
    run(in, n, false, sink);
}

void StreamResampler::finish(const SampleSink& sink) {
    if (!passthrough_) run(nullptr, 0, true, sink);
}

AudioInfo decode_file(const std::string& path, int target_rate_hz, const SampleSink& sink,
                      std::vector<std::string>& warnings, const DecodeParams& params) {
    const StderrMute mute;
    SF_INFO sfinfo{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &sfinfo));
    if (!file) {
        const int err = sf_error(nullptr);
        // libsndfile reports an undecodable MP3 as a "system" error; say what it means.
        const std::string why = err == SF_ERR_UNRECOGNISED_FORMAT || err == SF_ERR_SYSTEM
                                    ? "unsupported or corrupt audio format"
                                    : sf_error_number(err);
        throw DecodeError(path + ": cannot decode: " + why);
    }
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

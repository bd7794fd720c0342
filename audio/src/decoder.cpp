// SPDX-License-Identifier: GPL-3.0-or-later
#include "decoder.h"

#include "peak_envelope.h"

#include "choreoseg/core/input_limits.h"

#include <fcntl.h>
#include <samplerate.h>
#include <sndfile.h>
#include <unistd.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>

namespace choreoseg::audio {

namespace {
// Linear interpolation after our own anti-alias filter: see StreamResampler in decoder.h.
constexpr int kConverter = SRC_LINEAR;
constexpr std::size_t kResampleOutFrames = 16384;
}  // namespace

// Rates a decoder may hand over: below 1 kHz there is no music to hear, and libsamplerate
// refuses conversion ratios beyond 256 (44.1 kHz / 256 = 172 Hz, 16 kHz * 48 = 768 kHz).
const int kMinRateHz = 1000;
const int kMaxRateHz = 768000;

namespace {

// libsndfile's MP3 decoder (mpg123) prints resync notes straight to stderr; our errors
// must stay one line, so stderr is muted while libsndfile opens a file and, for MP3, while it
// reads; then it is restored.
class StderrMute {
  public:
    // Reference-counted across threads: fd 2 is process-wide, so with concurrent decodes
    // (batch --jobs N) only the first entrant may save the real stderr and only the last
    // leaver may restore it; otherwise a thread could save the muted handle and restore
    // /dev/null for good.
    StderrMute() {
        const std::lock_guard<std::mutex> lock(mutex());
        if (depth()++ > 0) return;
        saved() = ::dup(STDERR_FILENO);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved() >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~StderrMute() {
        const std::lock_guard<std::mutex> lock(mutex());
        if (--depth() > 0) return;
        if (saved() >= 0) {
            ::dup2(saved(), STDERR_FILENO);
            ::close(saved());
            saved() = -1;
        }
    }
    StderrMute(const StderrMute&) = delete;
    StderrMute& operator=(const StderrMute&) = delete;

  private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static int& depth() {
        static int d = 0;
        return d;
    }
    static int& saved() {
        static int fd = -1;
        return fd;
    }
};

// fd 2 is process-wide: while it is muted, every thread's messages are lost (batch --jobs N
// reports failures as they happen). Only mpg123 prints on its own, and it may do so while
// reading, so stderr stays muted for MP3 and is restored right after opening anything else.
void keep_muted_only_for_mpeg(std::optional<StderrMute>& mute, const SF_INFO& sfinfo) {
    if ((sfinfo.format & SF_FORMAT_TYPEMASK) != SF_FORMAT_MPEG) mute.reset();
}

// The mean of the channels. It is NaN or infinite exactly when the channels' sum is (the
// scale, 1/channels, is at most 1), so the finiteness check may look at the mean.
void mix_to_mono(const float* interleaved, std::size_t n, std::size_t ch, float* mono) {
    const float scale = 1.0f / static_cast<float>(ch);
    if (ch == 2) {  // the common case, as a loop the compiler vectorises
        for (std::size_t i = 0; i < n; ++i)
            mono[i] = (0.0f + interleaved[2 * i] + interleaved[2 * i + 1]) * scale;
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        float s = 0;
        for (std::size_t c = 0; c < ch; ++c) s += interleaved[i * ch + c];
        mono[i] = s * scale;
    }
}

// Index of the first NaN or infinite sample, n when there is none. A branch-free scan first:
// the check runs over every sample of every file.
std::size_t first_non_finite(const float* x, std::size_t n) {
    bool all_finite = true;
    for (std::size_t i = 0; i < n; ++i) all_finite &= std::abs(x[i]) <= FLT_MAX;
    if (all_finite) return n;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(x[i])) return i;
    return n;
}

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

namespace {
// One biquad step, transposed direct form II in double: stable at cutoffs far below the rate.
template <class Biquad>
inline double cascade_step_one(Biquad& s, double v) {
    const double out = s.b0 * v + s.z1;
    s.z1 = s.b1 * v - s.a1 * out + s.z2;
    s.z2 = s.b2 * v - s.a2 * out;
    return out;
}

// One sample through the whole cascade.
template <class Stages>
inline double cascade_step(Stages& stages, float x) {
    double v = x;
    for (auto& s : stages) v = cascade_step_one(s, v);
    return v;
}

// The same with the stage count known at compile time and the states in a local array: the
// compiler keeps them in registers instead of storing and reloading them every sample.
template <std::size_t N, class Biquad>
void run_cascade(std::vector<Biquad>& stages, const float* x, double* y, std::size_t n) {
    std::array<Biquad, N> local;
    std::copy_n(stages.begin(), N, local.begin());
    for (std::size_t i = 0; i < n; ++i) y[i] = cascade_step(local, x[i]);
    std::copy_n(local.begin(), N, stages.begin());
}

#if defined(__SSE2__)
// The default four stages as two pairs, one SSE2 register of two doubles per pair, skewed:
// in step t the pair (0, 1) filters samples t and t - 1, the pair (2, 3) samples t - 2 and
// t - 3. Each lane does the scalar step's operations in its order (no fused multiply-add), and
// every stage still sees its samples in order, so the output is the same to the bit at half
// the instructions.
template <class Biquad>
void run_four_stages_paired(std::vector<Biquad>& stages, const float* x, double* y, std::size_t n) {
    if (n < 4) return run_cascade<4>(stages, x, y, n);
    auto& s = stages;
    double y0 = cascade_step_one(s[0], x[0]);  // the latest outputs of stages 0, 1 and 2
    double y1 = cascade_step_one(s[1], y0);
    y0 = cascade_step_one(s[0], x[1]);
    double y2 = cascade_step_one(s[2], y1);
    y1 = cascade_step_one(s[1], y0);
    y0 = cascade_step_one(s[0], x[2]);
    const auto pair = [&](double Biquad::*field, std::size_t first) {
        return _mm_set_pd(s[first + 1].*field, s[first].*field);  // lane 0: the first stage
    };
    const __m128d pb0 = pair(&Biquad::b0, 0), pb1 = pair(&Biquad::b1, 0),
                  pb2 = pair(&Biquad::b2, 0), pa1 = pair(&Biquad::a1, 0),
                  pa2 = pair(&Biquad::a2, 0);
    const __m128d qb0 = pair(&Biquad::b0, 2), qb1 = pair(&Biquad::b1, 2),
                  qb2 = pair(&Biquad::b2, 2), qa1 = pair(&Biquad::a1, 2),
                  qa2 = pair(&Biquad::a2, 2);
    __m128d pz1 = pair(&Biquad::z1, 0), pz2 = pair(&Biquad::z2, 0);
    __m128d qz1 = pair(&Biquad::z1, 2), qz2 = pair(&Biquad::z2, 2);
    __m128d p_out = _mm_set_pd(y1, y0), q_out = _mm_set_pd(0.0, y2);
    for (std::size_t t = 3; t < n; ++t) {
        const __m128d pv = _mm_unpacklo_pd(_mm_set_sd(static_cast<double>(x[t])), p_out);
        const __m128d qv = _mm_shuffle_pd(p_out, q_out, 0b01);  // (stage 1's, stage 2's)
        p_out = _mm_add_pd(_mm_mul_pd(pb0, pv), pz1);
        pz1 = _mm_add_pd(_mm_sub_pd(_mm_mul_pd(pb1, pv), _mm_mul_pd(pa1, p_out)), pz2);
        pz2 = _mm_sub_pd(_mm_mul_pd(pb2, pv), _mm_mul_pd(pa2, p_out));
        q_out = _mm_add_pd(_mm_mul_pd(qb0, qv), qz1);
        qz1 = _mm_add_pd(_mm_sub_pd(_mm_mul_pd(qb1, qv), _mm_mul_pd(qa1, q_out)), qz2);
        qz2 = _mm_sub_pd(_mm_mul_pd(qb2, qv), _mm_mul_pd(qa2, q_out));
        y[t - 3] = _mm_cvtsd_f64(_mm_unpackhi_pd(q_out, q_out));
    }
    const auto unpair = [&](double Biquad::*field, std::size_t first, __m128d v) {
        s[first].*field = _mm_cvtsd_f64(v);
        s[first + 1].*field = _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
    };
    unpair(&Biquad::z1, 0, pz1), unpair(&Biquad::z2, 0, pz2);
    unpair(&Biquad::z1, 2, qz1), unpair(&Biquad::z2, 2, qz2);
    y0 = _mm_cvtsd_f64(p_out);
    y1 = _mm_cvtsd_f64(_mm_unpackhi_pd(p_out, p_out));
    y2 = _mm_cvtsd_f64(q_out);
    // Draining: the last three samples through the stages still behind.
    y[n - 3] = cascade_step_one(s[3], y2);
    y2 = cascade_step_one(s[2], y1);
    y1 = cascade_step_one(s[1], y0);
    y[n - 2] = cascade_step_one(s[3], y2);
    y2 = cascade_step_one(s[2], y1);
    y[n - 1] = cascade_step_one(s[3], y2);
}
#endif
}  // namespace

namespace {
#if defined(__SSE2__)
// Subnormal doubles flushed to zero while the filter runs (this thread's SSE control word,
// restored after). In digital silence the filter's states decay into the subnormal range,
// where every operation costs ~100 cycles: a song with silent gaps took three times as long.
// A subnormal double (< 2.2e-308) is 0 as a float anyway, and it is too small to change a
// sum with anything a float input brings, so once the doubles are converted to floats
// (after the control word is restored: it would flush subnormal floats too) every output
// sample has the same value.
class FlushSubnormals {
  public:
    FlushSubnormals() : saved_(_mm_getcsr()) {
        _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
    }
    ~FlushSubnormals() { _mm_setcsr(saved_); }
    FlushSubnormals(const FlushSubnormals&) = delete;
    FlushSubnormals& operator=(const FlushSubnormals&) = delete;

  private:
    static constexpr unsigned kFlushToZero = 0x8000;       // MXCSR.FTZ: subnormal results -> 0
    static constexpr unsigned kDenormalsAreZero = 0x0040;  // MXCSR.DAZ: subnormal inputs -> 0
    unsigned saved_;
};
#else
struct FlushSubnormals {};  // elsewhere the filter runs as it is
#endif
}  // namespace

void ButterworthLowpass::process(float* x, std::size_t n) {
    filtered_.resize(n);
    double* y = filtered_.data();
    {
        const FlushSubnormals flush;
        // Sample-outer loop: the stages' recursions are independent chains the CPU overlaps.
        switch (stages_.size()) {
            case 2:
                run_cascade<2>(stages_, x, y, n);
                break;
#if defined(__SSE2__)
            case 4:  // the default 8th order
                run_four_stages_paired(stages_, x, y, n);
                break;
#else
            case 4:         // the default 8th order
                run_cascade<4>(stages_, x, y, n);
                break;
#endif
            default:
                for (std::size_t i = 0; i < n; ++i) y[i] = cascade_step(stages_, x[i]);
        }
    }
    for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<float>(y[i]);
}

StreamResampler::StreamResampler(int from_rate_hz, int to_rate_hz, const ResampleParams& p) {
    passthrough_ = from_rate_hz == to_rate_hz;
    ratio_ = static_cast<double>(to_rate_hz) / from_rate_hz;
    if (passthrough_) return;
    if (to_rate_hz < from_rate_hz)
        lowpass_.emplace_back(p.cutoff_fraction * to_rate_hz, static_cast<double>(from_rate_hz),
                              p.lowpass_order);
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
        if (d.output_frames_gen > 0)
            sink(out_.data(), static_cast<std::size_t>(d.output_frames_gen));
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

namespace {
// Bytes in memory as a libsndfile virtual file.
struct MemoryFile {
    const unsigned char* data;
    sf_count_t size;
    sf_count_t pos = 0;
};

SF_VIRTUAL_IO memory_io() {
    SF_VIRTUAL_IO io{};
    io.get_filelen = [](void* u) { return static_cast<MemoryFile*>(u)->size; };
    io.seek = [](sf_count_t off, int whence, void* u) {
        auto* m = static_cast<MemoryFile*>(u);
        const sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? m->pos : m->size;
        m->pos = std::clamp<sf_count_t>(base + off, 0, m->size);
        return m->pos;
    };
    io.read = [](void* dst, sf_count_t n, void* u) {
        auto* m = static_cast<MemoryFile*>(u);
        const sf_count_t k = std::max<sf_count_t>(0, std::min(n, m->size - m->pos));
        if (k > 0) std::memcpy(dst, m->data + m->pos, static_cast<std::size_t>(k));
        m->pos += k;
        return k;
    };
    io.write = [](const void*, sf_count_t, void*) { return sf_count_t{0}; };
    io.tell = [](void* u) { return static_cast<MemoryFile*>(u)->pos; };
    return io;
}

AudioInfo decode_open(SNDFILE* opened, SF_INFO sfinfo, const std::string& path, int target_rate_hz,
                      const SampleSink& sink, std::vector<std::string>& warnings,
                      const DecodeParams& params, PeakEnvelope* envelope) {
    std::unique_ptr<SNDFILE, SndfileCloser> file(opened);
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
    if (sfinfo.samplerate < kMinRateHz || sfinfo.samplerate > kMaxRateHz)
        throw DecodeError(path + ": unsupported sample rate " + std::to_string(sfinfo.samplerate) +
                          " Hz (" + std::to_string(kMinRateHz) + " to " +
                          std::to_string(kMaxRateHz) + " Hz)");

    // The analysis keeps features per 10 ms frame, so length is memory: refuse a declared
    // duration over the limit before decoding, and a stream of unknown length once it passes it.
    const double max_s = input_limits().max_audio_duration_s;
    const auto over_limit = [&](sf_count_t frames) {
        return static_cast<double>(frames) / sfinfo.samplerate > max_s;
    };
    const auto hours = [](double s) { return std::to_string(static_cast<long long>(std::ceil(s / 3600.0))); };
    if (sfinfo.frames != SF_COUNT_MAX && over_limit(sfinfo.frames))
        throw DecodeError(path + ": header declares " + std::to_string(sfinfo.frames) + " frames (about " +
                          hours(static_cast<double>(sfinfo.frames) / sfinfo.samplerate) +
                          " h of audio), over the " + hours(max_s) + " h limit");
    StreamResampler resampler(sfinfo.samplerate, target_rate_hz);
    std::optional<PeakEnvelopeMeter> meter;
    if (envelope) meter.emplace(params.envelope_step_s, sfinfo.samplerate);
    const auto ch = static_cast<std::size_t>(sfinfo.channels);
    std::vector<float> interleaved(params.block_frames * ch);
    std::vector<float> mono(params.block_frames);
    sf_count_t total = 0;
    for (;;) {
        const sf_count_t got = sf_readf_float(file.get(), interleaved.data(),
                                              static_cast<sf_count_t>(params.block_frames));
        if (got <= 0) break;
        const auto n = static_cast<std::size_t>(got);
        mix_to_mono(interleaved.data(), n, ch, mono.data());
        if (const auto bad = first_non_finite(mono.data(), n); bad < n)
            throw DecodeError(path + ": sample " +
                              std::to_string(total + static_cast<sf_count_t>(bad)) +
                              " is NaN or infinite");
        resampler.push(mono.data(), n, sink);
        if (meter) meter->push(interleaved.data(), n, ch);
        total += got;
        if (over_limit(total))
            throw DecodeError(path + ": audio runs past the " + hours(max_s) + " h limit");
    }
    if (sf_error(file.get()) != SF_ERR_NO_ERROR && total == 0)
        throw DecodeError(path + ": cannot decode: " + sf_strerror(file.get()));
    if (total == 0) throw DecodeError(path + ": no audio samples could be decoded");
    if (sfinfo.frames > 0 && sfinfo.frames != SF_COUNT_MAX && total < sfinfo.frames)
        warnings.push_back(path + ": file is truncated: header declares " +
                           std::to_string(sfinfo.frames) + " frames, decoded " +
                           std::to_string(total));
    resampler.finish(sink);
    if (meter) *envelope = meter->finish();
    info.duration_s = static_cast<double>(total) / sfinfo.samplerate;
    return info;
}
}  // namespace

AudioInfo decode_file(const std::string& path, int target_rate_hz, const SampleSink& sink,
                      std::vector<std::string>& warnings, const DecodeParams& params,
                      PeakEnvelope* envelope) {
    std::optional<StderrMute> mute(std::in_place);
    SF_INFO sfinfo{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &sfinfo);
    keep_muted_only_for_mpeg(mute, sfinfo);
    return decode_open(f, sfinfo, path, target_rate_hz, sink, warnings, params, envelope);
}

AudioInfo decode_memory(const void* data, std::size_t size, const std::string& name,
                        int target_rate_hz, const SampleSink& sink,
                        std::vector<std::string>& warnings, const DecodeParams& params,
                        PeakEnvelope* envelope) {
    std::optional<StderrMute> mute(std::in_place);
    MemoryFile mem{static_cast<const unsigned char*>(data), static_cast<sf_count_t>(size)};
    SF_VIRTUAL_IO io = memory_io();
    SF_INFO sfinfo{};
    SNDFILE* f = size ? sf_open_virtual(&io, SFM_READ, &sfinfo, &mem) : nullptr;
    keep_muted_only_for_mpeg(mute, sfinfo);
    if (!size) throw DecodeError(name + ": cannot decode: empty input");
    return decode_open(f, sfinfo, name, target_rate_hz, sink, warnings, params, envelope);
}

}  // namespace choreoseg::audio

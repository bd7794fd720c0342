// SPDX-License-Identifier: GPL-3.0-or-later
#include "beat_activation.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "choreoseg/audio/analyze.h"

namespace choreoseg::audio {

// Generated at build time from data/models/beat_tcn_v1.bin (audio/CMakeLists.txt).
extern const unsigned char kShippedBeatModel[];
extern const std::size_t kShippedBeatModelSize;

namespace {
constexpr char kMagic[8] = {'C', 'S', 'B', 'T', 'C', 'N', 0, 1};
constexpr char kEnd[8] = {'T', 'C', 'N', 'E', 'N', 'D', 0, 0};
constexpr std::int32_t kVersion = 1;
// Generous bounds: a header beyond them is corruption, not a bigger model.
constexpr std::int32_t kMaxDim = 4096, kMaxKernel = 64, kMaxLayers = 64, kMaxDilation = 1 << 16;

// Little-endian reader over the weights buffer; every read is bounds-checked.
class Reader {
  public:
    Reader(const unsigned char* d, std::size_t n, const std::string& name)
        : d_(d), n_(n), name_(name) {}
    [[noreturn]] void fail(const std::string& why) const {
        throw DecodeError(name_ + ": not a usable beat model (" + why + ")");
    }
    void need(std::size_t k) const {
        if (n_ - pos_ < k) fail("truncated");
    }
    std::int32_t i32() {
        need(4);
        std::uint32_t v = 0;
        for (int b = 0; b < 4; ++b) v |= static_cast<std::uint32_t>(d_[pos_ + b]) << (8 * b);
        pos_ += 4;
        return static_cast<std::int32_t>(v);
    }
    float f32() { return std::bit_cast<float>(static_cast<std::uint32_t>(i32())); }
    std::int32_t dim(std::int32_t lo, std::int32_t hi, const char* what) {
        const auto v = i32();
        if (v < lo || v > hi) fail(std::string("bad ") + what);
        return v;
    }
    bool match(const char (&m)[8]) {
        need(8);
        const bool ok = std::memcmp(d_ + pos_, m, 8) == 0;
        pos_ += 8;
        return ok;
    }
    std::size_t left() const { return n_ - pos_; }

  private:
    const unsigned char* d_;
    std::size_t n_, pos_ = 0;
    std::string name_;
};

// Reads a torch Conv1d weight (out, in, k) and bias (out).
void read_conv(Reader& r, int out, int in, int k, int dilation, auto& conv) {
    r.need(static_cast<std::size_t>(out) * in * k * 4 + static_cast<std::size_t>(out) * 4);
    conv.dilation = dilation;
    conv.taps.assign(static_cast<std::size_t>(k), Eigen::MatrixXf(out, in));
    for (int o = 0; o < out; ++o)
        for (int i = 0; i < in; ++i)
            for (int j = 0; j < k; ++j) conv.taps[static_cast<std::size_t>(j)](o, i) = r.f32();
    conv.bias.resize(out);
    for (int o = 0; o < out; ++o) conv.bias(o) = r.f32();
}

float elu(float x) { return x > 0 ? x : std::expm1(x); }
float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }
}  // namespace

BeatActivationModel BeatActivationModel::from_bytes(const unsigned char* data, std::size_t size,
                                                    const std::string& name) {
    Reader r(data, size, name);
    if (!r.match(kMagic)) r.fail("wrong magic");
    if (r.i32() != kVersion) r.fail("unsupported version");
    BeatActivationModel m;
    m.bands_ = r.dim(1, kMaxDim, "band count");
    const int ch = r.dim(1, kMaxDim, "channel count");
    const int fk = r.dim(1, kMaxKernel, "front kernel");
    const int k = r.dim(1, kMaxKernel, "kernel");
    const int n = r.dim(0, kMaxLayers, "layer count");
    std::vector<int> dil(static_cast<std::size_t>(n));
    for (auto& d : dil) d = r.dim(1, kMaxDilation, "dilation");
    if (fk % 2 == 0 || k % 2 == 0) r.fail("even kernel");
    const int in = 2 * m.bands_;
    r.need(static_cast<std::size_t>(in) * 8);
    m.mean_.resize(in);
    m.inv_std_.resize(in);
    for (int i = 0; i < in; ++i) m.mean_(i) = r.f32();
    for (int i = 0; i < in; ++i) {
        const float s = r.f32();
        if (!(s > 0) || !std::isfinite(s)) r.fail("non-positive scale");
        m.inv_std_(i) = 1.0f / s;
    }
    read_conv(r, ch, in, fk, 1, m.front_);
    m.layers_.resize(static_cast<std::size_t>(n));
    for (int l = 0; l < n; ++l)
        read_conv(r, ch, ch, k, dil[static_cast<std::size_t>(l)],
                  m.layers_[static_cast<std::size_t>(l)]);
    read_conv(r, 2, ch, 1, 1, m.head_);
    if (!r.match(kEnd) || r.left() != 0) r.fail("size does not match its header");
    return m;
}

BeatActivationModel BeatActivationModel::from_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw DecodeError(path + ": cannot read the beat model");
    const std::vector<unsigned char> buf((std::istreambuf_iterator<char>(f)),
                                         std::istreambuf_iterator<char>());
    if (f.bad()) throw DecodeError(path + ": cannot read the beat model");
    return from_bytes(buf.data(), buf.size(), path);
}

BeatActivationModel BeatActivationModel::shipped() {
    return from_bytes(kShippedBeatModel, kShippedBeatModelSize, "<shipped beat model>");
}

Eigen::MatrixXf BeatActivationModel::apply(const Conv& c, const Eigen::MatrixXf& in) {
    const long T = in.cols();
    const long k = static_cast<long>(c.taps.size());
    const long pad = c.dilation * (k / 2);
    Eigen::MatrixXf padded = Eigen::MatrixXf::Zero(in.rows(), T + 2 * pad);
    padded.middleCols(pad, T) = in;
    Eigen::MatrixXf out = c.bias.replicate(1, T);
    for (long j = 0; j < k; ++j)
        out.noalias() += c.taps[static_cast<std::size_t>(j)] * padded.middleCols(j * c.dilation, T);
    return out;
}

BeatActivations BeatActivationModel::run(const Spectrogram& s) const {
    if (s.bands != bands_)
        throw std::invalid_argument("beat model expects " + std::to_string(bands_) +
                                    " bands, got " + std::to_string(s.bands));
    const long T = static_cast<long>(s.frames());
    BeatActivations a;
    a.frame_rate_hz = s.frame_rate_hz;
    if (T == 0) return a;
    // Columns are frames: the bands, then their rectified increase since the previous frame.
    const Eigen::Map<const Eigen::MatrixXf> x(s.values.data(), bands_, T);
    Eigen::MatrixXf z(2 * bands_, T);
    z.topRows(bands_) = x;
    z.bottomRows(bands_).col(0).setZero();
    z.bottomRows(bands_).rightCols(T - 1) =
        (x.rightCols(T - 1) - x.leftCols(T - 1)).cwiseMax(0.0f);
    z = ((z.colwise() - mean_).array().colwise() * inv_std_.array()).matrix();
    Eigen::MatrixXf h = apply(front_, z).unaryExpr(&elu);
    for (const Conv& c : layers_) h += apply(c, h).unaryExpr(&elu);
    const Eigen::MatrixXf logits = apply(head_, h);
    a.beat.resize(static_cast<std::size_t>(T));
    a.downbeat.resize(static_cast<std::size_t>(T));
    for (long t = 0; t < T; ++t) {
        a.beat[static_cast<std::size_t>(t)] = sigmoid(logits(0, t));
        a.downbeat[static_cast<std::size_t>(t)] = sigmoid(logits(1, t));
    }
    return a;
}

}  // namespace choreoseg::audio

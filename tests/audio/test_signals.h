// SPDX-License-Identifier: GPL-3.0-or-later
// Tiny drum-machine signals with exact beat truth for the audio tests (kick, hat, tone).
#pragma once

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace choreoseg::test {

struct DrumSpec {
    std::vector<double> beats;  // truth, seconds
    int meter = 4;
    std::size_t first_downbeat = 0;  // index into beats
    bool offbeat_hats = false;       // loud hats half a beat late (the anti-phase trap)
    bool chord_per_bar = true;       // a bass tone that changes each bar (harmonic cue)
    double duration_s = 20;
    int rate = 44100;
};

inline std::vector<double> steady_beats(double bpm, double first_s, double end_s) {
    std::vector<double> b;
    for (double t = first_s; t < end_s; t += 60.0 / bpm) b.push_back(t);
    return b;
}

inline void add_kick(std::vector<float>& x, int rate, double t, float gain) {
    const auto start = static_cast<long>(std::lround(t * rate));
    for (long i = 0; i < static_cast<long>(0.15 * rate); ++i) {
        const long k = start + i;
        if (k < 0 || k >= static_cast<long>(x.size())) continue;
        const double s = static_cast<double>(i) / rate;
        const double f = 50 + 100 * std::exp(-s * 40);  // swept sine: a kick drum
        x[static_cast<std::size_t>(k)] +=
            gain * static_cast<float>(std::exp(-s * 25) * std::sin(2 * std::numbers::pi * f * s));
    }
}

inline void add_hat(std::vector<float>& x, int rate, double t, float gain, std::mt19937& rng) {
    std::normal_distribution<float> n(0, 1);
    const auto start = static_cast<long>(std::lround(t * rate));
    float prev = 0;
    for (long i = 0; i < static_cast<long>(0.04 * rate); ++i) {
        const long k = start + i;
        if (k < 0 || k >= static_cast<long>(x.size())) continue;
        const float w = n(rng);
        const float hp = w - prev;  // crude high-pass: hats are bright
        prev = w;
        x[static_cast<std::size_t>(k)] +=
            gain * hp * static_cast<float>(std::exp(-static_cast<double>(i) / rate * 80));
    }
}

inline std::vector<float> render_drums(const DrumSpec& s) {
    std::vector<float> x(static_cast<std::size_t>(s.duration_s * s.rate), 0.0f);
    std::mt19937 rng(7);
    static const double kRootsHz[] = {110.0, 146.83, 130.81, 98.0};
    for (std::size_t i = 0; i < s.beats.size(); ++i) {
        const bool down = i >= s.first_downbeat &&
                          (i - s.first_downbeat) % static_cast<std::size_t>(s.meter) == 0;
        add_kick(x, s.rate, s.beats[i], down ? 0.6f : 0.35f);
        // After the last beat, one more period (or the end of the piece when there is one beat).
        const double next = i + 1 < s.beats.size() ? s.beats[i + 1]
                            : i > 0                ? s.beats[i] + (s.beats[i] - s.beats[i - 1])
                                                   : s.duration_s;
        if (s.offbeat_hats)
            add_hat(x, s.rate, 0.5 * (s.beats[i] + next), 0.5f, rng);
        else
            add_hat(x, s.rate, s.beats[i], 0.1f, rng);
        if (s.chord_per_bar) {
            const long bar = (static_cast<long>(i) - static_cast<long>(s.first_downbeat)) / s.meter;
            const double f = kRootsHz[((bar % 4) + 4) % 4];
            for (auto k = static_cast<std::size_t>(s.beats[i] * s.rate);
                 k < static_cast<std::size_t>(next * s.rate) && k < x.size(); ++k)
                x[k] += 0.08f *
                        static_cast<float>(
                            std::sin(2 * std::numbers::pi * f * static_cast<double>(k) / s.rate) +
                            0.5 * std::sin(2 * std::numbers::pi * 2.5198 * f *
                                           static_cast<double>(k) / s.rate));
        }
    }
    return x;
}

inline std::vector<float> resample_naive(const std::vector<float>& x, int from, int to) {
    // Linear interpolation is enough for test fixtures; the code under test resamples properly.
    std::vector<float> y(static_cast<std::size_t>(static_cast<double>(x.size()) * to / from));
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double p = static_cast<double>(i) * from / to;
        const auto k = static_cast<std::size_t>(p);
        const double f = p - static_cast<double>(k);
        y[i] = static_cast<float>(x[k] * (1 - f) + (k + 1 < x.size() ? x[k + 1] : 0.0f) * f);
    }
    return y;
}

// Writes mono `x` duplicated on `channels` channels with libsndfile; returns false if the
// format is not available in this libsndfile.
inline bool write_sound(const std::string& path, const std::vector<float>& x, int rate, int format,
                        int channels = 1) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = channels;
    info.format = format;
    if (!sf_format_check(&info)) return false;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    if (!f) return false;
    sf_command(f, SFC_SET_CLIPPING, nullptr, SF_TRUE);  // integer codecs (FLAC) reject overflow
    std::vector<float> inter(x.size() * static_cast<std::size_t>(channels));
    for (std::size_t i = 0; i < x.size(); ++i)
        for (int c = 0; c < channels; ++c)
            inter[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] = x[i];
    const sf_count_t written = sf_writef_float(f, inter.data(), static_cast<sf_count_t>(x.size()));
    sf_close(f);
    return written == static_cast<sf_count_t>(x.size());
}

// Fraction of truth beats with an estimate within tol_s.
inline double hit_rate(const std::vector<double>& truth, const std::vector<double>& est,
                       double tol_s) {
    if (truth.empty()) return 0;
    std::size_t hits = 0;
    for (double t : truth) {
        for (double e : est)
            if (std::abs(e - t) <= tol_s) {
                ++hits;
                break;
            }
    }
    return static_cast<double>(hits) / static_cast<double>(truth.size());
}

// The largest distance from a truth beat to its nearest estimate (1e9 when there is none).
inline double worst_miss_s(const std::vector<double>& truth, const std::vector<double>& est) {
    double worst = 0;
    for (double t : truth) {
        double d = 1e9;
        for (double e : est) d = std::min(d, std::abs(e - t));
        worst = std::max(worst, d);
    }
    return worst;
}

}  // namespace choreoseg::test

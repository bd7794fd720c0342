// SPDX-License-Identifier: GPL-3.0-or-later
// Bar phase when kicks fall on beats 1 and 3: only the bass line's chord change tells the
// bar line from the half bar (the commonest GTZAN downbeat error before the bass cue).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "audio/test_signals.h"
#include "choreoseg/audio/analyze.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
constexpr int kBarTestRate = 22050;

struct HalfBarPiece {
    std::vector<double> beats;
    std::size_t first_downbeat = 1;  // one pickup beat
    float kick_on_one = 0.45f;
    float kick_on_three = 0.6f;  // louder than on 1: kicks alone put the bar on beat 3
    bool bass = true;
};

// Kicks on 1 and 3, hats on every beat, and (optionally) a bass note per bar whose root
// changes on the bar line. The bass is a pure tone below 110 Hz, out of reach of the main
// 110-2000 Hz chroma: nothing else marks the bar.
std::vector<float> render(const HalfBarPiece& p, double duration_s) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kBarTestRate), 0.0f);
    std::mt19937 rng(11);
    static const double kRootsHz[] = {65.41, 82.41, 55.0, 73.42};  // C2 E2 A1 D2
    for (std::size_t i = 0; i < p.beats.size(); ++i) {
        const long pos = (static_cast<long>(i) - static_cast<long>(p.first_downbeat)) % 4;
        const long in_bar = (pos + 4) % 4;
        if (in_bar == 0) add_kick(x, kBarTestRate, p.beats[i], p.kick_on_one);
        if (in_bar == 2) add_kick(x, kBarTestRate, p.beats[i], p.kick_on_three);
        add_hat(x, kBarTestRate, p.beats[i], 0.15f, rng);
        if (!p.bass) continue;
        const long bar = (static_cast<long>(i) - static_cast<long>(p.first_downbeat) + 4) / 4;
        const double f = kRootsHz[bar % 4];
        const double next = i + 1 < p.beats.size() ? p.beats[i + 1] : duration_s;
        for (auto k = static_cast<std::size_t>(p.beats[i] * kBarTestRate);
             k < static_cast<std::size_t>(next * kBarTestRate) && k < x.size(); ++k)
            x[k] += 0.12f * static_cast<float>(std::sin(2 * std::numbers::pi * f *
                                                        static_cast<double>(k) / kBarTestRate));
    }
    return x;
}

std::vector<double> truth_downbeats(const HalfBarPiece& p) {
    std::vector<double> t;
    for (std::size_t i = p.first_downbeat; i < p.beats.size(); i += 4) t.push_back(p.beats[i]);
    return t;
}

audio::AudioAnalysis run(const std::vector<float>& x) {
    return audio::analyze_samples(x.data(), x.size(), kBarTestRate, {}, "half_bar.wav");
}
}  // namespace

TEST(BarPhase, BassChordChangeOutvotesTheLouderKickOnBeatThree) {
    HalfBarPiece p;
    p.beats = steady_beats(112, 0.5, 21.5);
    const auto a = run(render(p, 22));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9)
        << "the bar must start where the bass changes root, not on the louder kick";
}

TEST(BarPhase, BassChordChangeAlsoWorksAtADifferentTempoAndPickup) {
    HalfBarPiece p;
    p.beats = steady_beats(96, 0.8, 22.0);
    p.first_downbeat = 3;
    const auto a = run(render(p, 22.5));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9);
}

TEST(BarPhase, WithoutABassLineTheKickAccentStillDecides) {
    // No bass: the louder kick marks the bar, and the bass rule must not overturn it.
    HalfBarPiece p;
    p.beats = steady_beats(112, 0.5, 21.5);
    p.bass = false;
    p.kick_on_one = 0.6f;
    p.kick_on_three = 0.35f;
    const auto a = run(render(p, 22));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9);
}

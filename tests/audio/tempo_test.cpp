// SPDX-License-Identifier: GPL-3.0-or-later
// The tempo stage on onset curves built by hand: metrical level, held tempo, periodicity.
#include "tempo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace choreoseg::audio;

namespace {
constexpr double kTempoFps = 100.0;

// Unit impulses on the beats of `bpm`, `sub_gain` on each subdivision (2 or 3 per beat).
std::vector<float> pulses(double bpm, double seconds, int subdivisions, float sub_gain,
                          float accent_every_other = 1.0f) {
    std::vector<float> x(static_cast<std::size_t>(seconds * kTempoFps), 0.0f);
    const double beat = 60.0 / bpm;
    int k = 0;
    for (double t = 0.3; t < seconds - 0.05; t += beat, ++k) {
        x[static_cast<std::size_t>(std::lround(t * kTempoFps))] += (k % 2) ? accent_every_other : 1.0f;
        for (int s = 1; s < subdivisions; ++s) {
            const auto i = static_cast<std::size_t>(std::lround((t + s * beat / subdivisions) * kTempoFps));
            if (i < x.size()) x[i] += sub_gain;
        }
    }
    return x;
}
}  // namespace

TEST(Tempo, EighthNotesDoNotDoubleTheBeat) {
    const TempoEstimator est(kTempoFps, 60, 200);
    for (double bpm : {100.0, 126.0}) {
        const auto e = est.global(pulses(bpm, 20, 2, 0.4f));
        ASSERT_TRUE(e) << bpm;
        EXPECT_NEAR(e->bpm, bpm, bpm * 0.01) << "eighths at 0.4 of the beat";
        EXPECT_GT(e->periodicity, 0.3);
    }
}

TEST(Tempo, TripletFeelIsHeardAtThreeHalves) {
    // The odd-ratio stage assumes the beat splits in two, so a beat that divides in three is
    // taken at 3/2 of its tempo: the blues-shuffle error of docs/beat-accuracy.md. This pins
    // that behaviour so a change to it is seen (and measured) rather than slipped in.
    const TempoEstimator est(kTempoFps, 60, 200);
    const auto e = est.global(pulses(96, 20, 3, 0.5f));
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->bpm, 144, 144 * 0.02);
}

TEST(Tempo, PriorDecidesAnEvenOctave) {
    // Every beat equal, nothing at the half beat: 60 and 120 explain the pulses equally
    // (120 exactly, 60 every other); the prior's centre is what decides.
    const auto x = pulses(120, 24, 1, 0.0f);
    TempoParams fast, slow;
    fast.prior_center_bpm = 130;
    slow.prior_center_bpm = 62;
    slow.prior_sigma_octaves = 0.3;
    const auto a = TempoEstimator(kTempoFps, 50, 200, fast).global(x);
    const auto b = TempoEstimator(kTempoFps, 50, 200, slow).global(x);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->bpm, 120, 2.4);
    EXPECT_NEAR(b->bpm, 60, 1.2);
}

TEST(Tempo, HeldTempoStaysWithinItsWindow) {
    const TempoEstimator est(kTempoFps, 60, 200);
    const auto x = pulses(100, 20, 2, 0.3f);
    const auto e = est.global(x, 96.0, 2.0);  // 4% off the music: the hold wins
    ASSERT_TRUE(e);
    EXPECT_LE(std::abs(e->bpm / 96.0 - 1), 0.02 + 1e-9);
    const auto period = est.local_period(x, 96.0, 3.0);
    for (double p : period) EXPECT_LE(std::abs(60.0 * kTempoFps / p / 96.0 - 1), 0.031);
}

TEST(Tempo, NoiseHasLowPeriodicity) {
    std::mt19937 rng(4);
    std::exponential_distribution<float> d(1.0f);
    std::vector<float> x(3000);
    for (auto& v : x) v = d(rng);
    const auto e = TempoEstimator(kTempoFps, 60, 200).global(x);
    ASSERT_TRUE(e);
    EXPECT_LT(e->periodicity, 0.1);
    EXPECT_GT(TempoEstimator(kTempoFps, 60, 200).global(pulses(110, 30, 2, 0.3f))->periodicity, 0.5);
}

TEST(Tempo, TooShortForThreeBeatsIsNullopt) {
    // Three beats at the fastest tempo (200 BPM) take 0.9 s: 0.5 s is too short.
    EXPECT_FALSE(TempoEstimator(kTempoFps, 60, 200).global(std::vector<float>(50, 1.0f)));
    EXPECT_TRUE(TempoEstimator(kTempoFps, 60, 200).global(std::vector<float>(95, 1.0f)));
}

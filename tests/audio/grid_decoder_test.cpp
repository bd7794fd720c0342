// SPDX-License-Identifier: GPL-3.0-or-later
// The decoder on activations built by hand (activation in, grid out): what a learned beat
// activation will feed it. Features are flat, so only the activation can place the beats.
#include "grid_decoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "audio/flat_onset_features.h"
#include "audio/test_signals.h"
#include "onset_features.h"

using namespace choreoseg;
using namespace choreoseg::audio;

namespace {
constexpr double kDecoderFps = 100.0;

// Gaussian bumps (sd 1.5 frames) at the given times: a smooth activation, mean ~1.
std::vector<float> bumps(const std::vector<double>& times_s, std::size_t frames) {
    std::vector<float> a(frames, 0.0f);
    for (double t : times_s)
        for (long k = std::lround(t * kDecoderFps) - 6; k <= std::lround(t * kDecoderFps) + 6; ++k)
            if (k >= 0 && k < static_cast<long>(frames)) {
                const double z = (static_cast<double>(k) - t * kDecoderFps) / 1.5;
                a[static_cast<std::size_t>(k)] += static_cast<float>(std::exp(-0.5 * z * z));
            }
    double m = 0;
    for (float v : a) m += v;
    m /= static_cast<double>(frames);
    for (auto& v : a) v = static_cast<float>(v / std::max(1e-9, m));
    return a;
}

// The flux gate reads the features, which are flat here: judge the activation alone.
AnalysisOptions activation_only() {
    AnalysisOptions o;
    o.tunables.min_onset_flux = 0;
    o.tunables.min_flux_peakiness = 0;
    return o;
}

double median_interval(const std::vector<double>& b) {
    std::vector<double> d;
    for (std::size_t i = 1; i < b.size(); ++i) d.push_back(b[i] - b[i - 1]);
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2];
}
}  // namespace

TEST(GridDecoder, PulsesBecomeBeatsAtTheirTempo) {
    const std::size_t n = 2000;  // 20 s
    const auto truth = test::steady_beats(112, 0.4, 19.6);
    GridDecoderParams p;
    p.beat_offset_s = 0;  // a hand-made activation has no onset lead
    const auto d = decode_grid(bumps(truth, n), test::flat_onset_features(n, kDecoderFps), activation_only(), p);
    ASSERT_TRUE(d.grid.tempo);
    EXPECT_NEAR(d.grid.tempo->bpm, 112, 112 * 0.01);
    ASSERT_TRUE(d.evidence.periodicity);
    EXPECT_GT(*d.evidence.periodicity, 0.5);
    EXPECT_LE(test::worst_miss_s(truth, d.grid.beats), 0.02);
    EXPECT_TRUE(d.warnings.empty());
}

TEST(GridDecoder, RandomActivationIsNoBeat) {
    const std::size_t n = 2000;
    std::mt19937 rng(5);
    std::exponential_distribution<float> e(1.0f);
    std::vector<float> a(n);
    for (auto& v : a) v = e(rng);
    auto o = activation_only();
    o.tunables.min_periodicity = 0.2;  // a regular pulse gives > 0.5 (test above)
    const auto d = decode_grid(a, test::flat_onset_features(n, kDecoderFps), o);
    EXPECT_FALSE(d.grid.tempo);
    EXPECT_TRUE(d.grid.beats.empty());
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("no beat"), std::string::npos);
}

TEST(GridDecoder, GivenTempoIsObeyedWithThePhaseOfThePulses) {
    const std::size_t n = 2000;
    const auto truth = test::steady_beats(100, 0.33, 19.6);
    AnalysisOptions o;
    o.bpm = 100;
    GridDecoderParams p;
    p.beat_offset_s = 0;
    // The pulses alone would be heard at 100; a 3:2 misreading of them must not leak in.
    const auto d = decode_grid(bumps(truth, n), test::flat_onset_features(n, kDecoderFps), o, p);
    ASSERT_TRUE(d.grid.tempo);
    EXPECT_NEAR(60.0 / median_interval(d.grid.beats), 100, 100 * 0.02);
    EXPECT_LE(test::worst_miss_s(truth, d.grid.beats), 0.02) << "phase from the activation";
}

TEST(GridDecoder, GivenTempoOnNoiseStillGivesBeatsAtThatTempo) {
    // A noise-like activation has onsets but no period: with --bpm the beats are laid at the
    // given tempo on the strongest of them, never "no beat".
    const std::size_t n = 2000;
    std::mt19937 rng(9);
    std::exponential_distribution<float> e(1.0f);
    std::vector<float> a(n);
    for (auto& v : a) v = e(rng);
    AnalysisOptions o;
    o.bpm = 90;
    const auto d = decode_grid(a, test::flat_onset_features(n, kDecoderFps), o);
    ASSERT_TRUE(d.grid.tempo);
    ASSERT_GE(d.grid.beats.size(), 20u);
    EXPECT_NEAR(60.0 / median_interval(d.grid.beats), 90, 90 * 0.02);
}

TEST(GridDecoder, GivenTempoWithoutAnyOnsetLaysTheGridAndWarns) {
    const std::size_t n = 1500;
    AnalysisOptions o;
    o.bpm = 120;
    const auto d = decode_grid(std::vector<float>(n, 0.0f), test::flat_onset_features(n, kDecoderFps), o);
    ASSERT_TRUE(d.grid.tempo);
    EXPECT_DOUBLE_EQ(d.grid.tempo->bpm, 120);
    ASSERT_GE(d.grid.beats.size(), 29u);
    EXPECT_NEAR(d.grid.beats[1] - d.grid.beats[0], 0.5, 1e-9);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("no onsets"), std::string::npos) << d.warnings[0];
}

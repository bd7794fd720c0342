// SPDX-License-Identifier: GPL-3.0-or-later
// The novelty curve alone: the one onset-strength signal the tempo and beat stages read,
// from frame features of generated signals or built by hand.
#include "novelty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "audio/test_signals.h"
#include "onset_features.h"

using namespace choreoseg;
using namespace choreoseg::audio;

namespace {
constexpr double kNoveltyFps = 100.0;  // frames per second of the onset features

OnsetFeatures analysed(const std::vector<float>& x) {
    OnsetAnalyzer a;
    a.push(x.data(), x.size());
    return a.finish();
}

double mean_of(const std::vector<float>& x) {
    return x.empty() ? 0.0 : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

// Mean of x over +-r frames around each time.
double mean_around(const std::vector<float>& x, const std::vector<double>& times_s, int r) {
    double s = 0;
    std::size_t n = 0;
    for (double t : times_s)
        for (long k = std::lround(t * kNoveltyFps) - r; k <= std::lround(t * kNoveltyFps) + r; ++k)
            if (k >= 0 && k < static_cast<long>(x.size())) s += x[static_cast<std::size_t>(k)], ++n;
    return n ? s / static_cast<double>(n) : 0.0;
}
}  // namespace

TEST(Novelty, SilenceIsZeroEverywhere) {
    const auto f = analysed(std::vector<float>(3 * OnsetParams{}.sample_rate_hz, 0.0f));
    const auto n = combine_novelty(f);
    ASSERT_EQ(n.size(), f.frames());
    EXPECT_EQ(*std::max_element(n.begin(), n.end()), 0.0f);
    const auto low = low_band_onset(f, NoveltyParams{}.low_onset_lag_frames);
    EXPECT_EQ(*std::max_element(low.begin(), low.end()), 0.0f);
}

TEST(Novelty, DrumHitsStandOutAndTheCurveHasMeanOne) {
    test::DrumSpec spec;
    spec.rate = OnsetParams{}.sample_rate_hz;
    spec.duration_s = 10.0;
    spec.beats = test::steady_beats(120.0, 0.5, 9.5);
    const auto n = combine_novelty(analysed(test::render_drums(spec)));
    EXPECT_NEAR(mean_of(n), 1.0, 1e-3);
    std::vector<double> between;
    for (std::size_t i = 0; i + 1 < spec.beats.size(); ++i)
        between.push_back(0.5 * (spec.beats[i] + spec.beats[i + 1]));
    // Half a beat after a hit, the curve is near zero; at the hits it is several times its mean.
    EXPECT_GT(mean_around(n, spec.beats, 3), 3.0);
    EXPECT_LT(mean_around(n, between, 3), 0.3);
}

TEST(Novelty, DetrendingRemovesASlowSwellButKeepsAnOnset) {
    std::vector<float> x(300);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(i) / 300.0f;
    x[150] += 5.0f;
    const int window = 100;
    const auto y = detrend_rectify(x, window);
    ASSERT_EQ(y.size(), x.size());
    EXPECT_GT(y[150], 4.9f);
    // Rectified: around the onset the local mean exceeds the ramp, and nothing goes negative.
    EXPECT_GE(*std::min_element(y.begin(), y.end()), 0.0f);
    for (std::size_t i = window / 2; i < x.size() - window / 2; ++i)
        if (i != 150) {
            EXPECT_LT(y[i], 1e-3f) << "frame " << i;
        }
}

TEST(Novelty, KickOnsetIsTheRiseOfLowBandEnergy) {
    OnsetFeatures f;
    f.frame_rate_hz = kNoveltyFps;
    f.low_energy = {0, 0, 0, 4, 4, 4, 4, 1, 1, 1};
    const auto k = low_band_onset(f, 1);
    ASSERT_EQ(k.size(), f.low_energy.size());
    // One rise (frame 3), normalised to mean 1 over the ten frames; falls are not onsets.
    for (std::size_t i = 0; i < k.size(); ++i) EXPECT_FLOAT_EQ(k[i], i == 3 ? 10.0f : 0.0f) << i;
}

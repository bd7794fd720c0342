// SPDX-License-Identifier: GPL-3.0-or-later
// The tempo-level features on onset curves built by hand, where each answer is known, and the
// weights file the level model reads.
#include "tempo_candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "choreoseg/audio/analyze.h"
#include "tempo.h"
#include "tempo_level_model.h"

using namespace choreoseg::audio;

namespace {
constexpr double kFps = 100.0;
constexpr double kSeconds = 30.0;

// Unit impulses every `period` frames from frame `start`, `sub_gain` at each of the
// `subdivisions` - 1 points between them.
std::vector<float> train(int period, int subdivisions = 1, float sub_gain = 0.0f, int start = 20) {
    std::vector<float> x(static_cast<std::size_t>(kSeconds * kFps), 0.0f);
    for (std::size_t t = static_cast<std::size_t>(start); t < x.size(); t += period) {
        x[t] = 1.0f;
        for (int s = 1; s < subdivisions; ++s) {
            const std::size_t u = t + static_cast<std::size_t>(s * period / subdivisions);
            if (u < x.size()) x[u] = sub_gain;
        }
    }
    return x;
}

std::vector<double> acf_of(const std::vector<float>& x) {
    return autocorrelation(x.data(), x.size(), 600);
}

double feature(const TempoFeatures& f, TempoFeature k) { return f[static_cast<std::size_t>(k)]; }

TempoFeatures features_of(const std::vector<float>& novelty, double bpm,
                          const std::vector<float>& low = {}, const std::vector<float>& high = {}) {
    const TempoEvidence ev(novelty, acf_of(novelty), low, high, kFps);
    return ev.features(bpm, 130.0, 0.9);
}
}  // namespace

TEST(TempoFeatures, PeriodicityAtTheBeatAndItsRelatives) {
    // 120 BPM = 50 frames; eighths at half the beat's strength.
    const auto x = train(50, 2, 0.5f);
    const auto at_beat = features_of(x, 120);
    EXPECT_GT(feature(at_beat, TempoFeature::AcfBeat), 0.9);
    EXPECT_GT(feature(at_beat, TempoFeature::Comb), 0.9);
    EXPECT_GT(feature(at_beat, TempoFeature::AcfHalf), 0.3) << "the eighths";
    EXPECT_LT(feature(at_beat, TempoFeature::AcfThird), 0.0) << "nothing a third of a beat away";
    EXPECT_GT(feature(at_beat, TempoFeature::AcfDouble), 0.9);
    // At 3:2 of the beat (180 BPM, 33.3 frames) the comb falls on no onset for two of its teeth.
    EXPECT_LT(feature(features_of(x, 180), TempoFeature::Comb), 0.5);
}

TEST(TempoFeatures, TripletsShowAtAThirdNotAHalf) {
    const auto x = train(60, 3, 0.5f);  // 100 BPM in triplets
    const auto f = features_of(x, 100);
    EXPECT_GT(feature(f, TempoFeature::AcfThird), 0.3);
    EXPECT_LT(feature(f, TempoFeature::AcfHalf), 0.0);
}

TEST(TempoFeatures, LogTempoTermsAreMeasuredInThePrior) {
    const auto x = train(50);
    const TempoEvidence ev(x, acf_of(x), {}, {}, kFps);
    EXPECT_NEAR(feature(ev.features(130, 130, 0.9), TempoFeature::TempoZ), 0.0, 1e-12);
    EXPECT_NEAR(feature(ev.features(260, 130, 0.9), TempoFeature::TempoZ), 1 / 0.9, 1e-9);
    EXPECT_NEAR(feature(ev.features(65, 130, 0.5), TempoFeature::TempoZ2), 4.0, 1e-9);
    // The interactions are the log tempo times the evidence.
    const auto f = ev.features(260, 130, 0.9);
    EXPECT_NEAR(feature(f, TempoFeature::TempoZxComb),
                feature(f, TempoFeature::TempoZ) * feature(f, TempoFeature::Comb), 1e-12);
    EXPECT_NEAR(feature(f, TempoFeature::TempoZxBeatContrast),
                feature(f, TempoFeature::TempoZ) * feature(f, TempoFeature::BeatContrast), 1e-12);
    // Moving the prior's centre moves the terms: --tempo-prior-center-bpm still means something.
    EXPECT_NEAR(feature(ev.features(65, 65, 0.9), TempoFeature::TempoZ), 0.0, 1e-12);
}

TEST(TempoFeatures, OnsetRateCountsPeaksAndIsReadPerCandidateBeat) {
    const auto x = train(50);  // two onsets a second
    const TempoEvidence ev(x, acf_of(x), {}, {}, kFps);
    EXPECT_NEAR(ev.onsets_per_s(), 2.0, 0.05);
    // One onset per beat at 120 BPM: log2(1)^2 = 0; two per beat at 60: 1; half at 240: 1.
    EXPECT_NEAR(feature(ev.features(120, 130, 0.9), TempoFeature::OnsetsPerBeatSq), 0.0, 0.01);
    EXPECT_NEAR(feature(ev.features(60, 130, 0.9), TempoFeature::OnsetsPerBeatSq), 1.0, 0.05);
    EXPECT_NEAR(feature(ev.features(240, 130, 0.9), TempoFeature::OnsetsPerBeatSq), 1.0, 0.05);
}

TEST(TempoFeatures, BeatContrastIsHighOnTheBeatAndNoneAtHalfTempo) {
    const auto x = train(50);
    // At the beat the half-beat positions are empty; at half tempo they hold beats too.
    EXPECT_GT(feature(features_of(x, 120), TempoFeature::BeatContrast), 2.0);
    EXPECT_NEAR(feature(features_of(x, 60), TempoFeature::BeatContrast), 0.0, 0.1);
}

TEST(TempoFeatures, BandCombsReadTheirOwnBands) {
    // Kick on the beat (120 BPM), hats on every eighth: the low band has no period at 240 BPM,
    // the high band has.
    const auto novelty = train(50, 2, 0.5f);
    const auto low = train(50), high = train(25);
    const auto f240 = features_of(novelty, 240, low, high);
    EXPECT_GT(feature(f240, TempoFeature::HighComb), 0.9);
    EXPECT_LT(feature(f240, TempoFeature::LowComb), 0.5);
    const auto f120 = features_of(novelty, 120, low, high);
    EXPECT_GT(feature(f120, TempoFeature::LowComb), 0.9);
    // Without band curves the combs read the novelty's.
    EXPECT_DOUBLE_EQ(feature(features_of(novelty, 240), TempoFeature::HighComb),
                     feature(features_of(novelty, 240), TempoFeature::Comb));
}

TEST(TempoFeatures, BandOnsetsSumOnlyTheGivenBands) {
    OnsetFeatures f;
    const std::size_t n = 400;
    f.low_energy.assign(n, 0.0f);
    f.band_flux.assign(n * kBands, 0.0f);
    for (std::size_t t = 0; t < n; t += 50) f.band_flux[t * kBands + 3] = 2.0f;  // band 3 only
    for (std::size_t t = 10; t < n; t += 50) f.band_flux[t * kBands + 0] = 1.0f;
    const auto low = band_onsets(f, 0, 1, 100);
    const auto high = band_onsets(f, 5, 6, 100);
    for (std::size_t t = 0; t < n; ++t) {
        EXPECT_EQ(high[t], 0.0f);
        if (t % 50 == 0) {
            EXPECT_EQ(low[t], 0.0f) << t;  // band 3's onsets are not in 0-1
        }
    }
    EXPECT_GT(low[60], 0.9f);  // band 0's, detrended by its 1-in-50 mean
}

TEST(TempoCandidates, ThePeakAndItsRelativesInsideTheRange) {
    const TempoEstimator est(kFps, 60, 200);
    const auto c = est.level_candidates(train(50, 2, 0.4f));
    ASSERT_FALSE(c.empty());
    auto has = [&](double bpm) {
        return std::any_of(c.begin(), c.end(),
                           [&](const TempoCandidate& k) { return std::abs(k.bpm / bpm - 1) < 0.04; });
    };
    EXPECT_TRUE(has(120));
    EXPECT_TRUE(has(60));
    EXPECT_TRUE(has(180));
    EXPECT_TRUE(has(80));
    EXPECT_FALSE(has(240)) << "outside --max-bpm";
    for (const auto& k : c) EXPECT_TRUE(k.bpm >= 60 && k.bpm <= 200) << k.bpm;
}

TEST(TempoLevelModel, ReadsAWeightsFileAndNamesTheBadLine) {
    const auto dir = std::filesystem::temp_directory_path() / "choreoseg_tempo_model_test";
    std::filesystem::create_directories(dir);
    std::string good = "choreoseg-tempo-level 1\nname t\n";
    for (std::size_t i = 0; i < kTempoFeatureCount; ++i)
        good += std::string(kTempoFeatureNames[i]) + " " + std::to_string(i) + "\n";
    const auto m = TempoLevelModel::from_text(good, "x");
    EXPECT_EQ(m.name(), "t");
    TempoFeatures ones;
    ones.fill(1.0);
    EXPECT_DOUBLE_EQ(m.score(ones), (kTempoFeatureCount - 1) * kTempoFeatureCount / 2.0);
    EXPECT_THROW(TempoLevelModel::from_text("choreoseg-tempo-level 1\ncomb 1\n", "x"), DecodeError);
    try {
        TempoLevelModel::from_text(good + "comb 2\n", "w.txt");
        FAIL();
    } catch (const DecodeError& e) {
        // Header, name, one line per feature, then the repeated one.
        const std::string where = "w.txt:" + std::to_string(kTempoFeatureCount + 3) + ":";
        EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
    EXPECT_THROW(TempoLevelModel::from_text("beat model\n", "x"), DecodeError);
    EXPECT_THROW(TempoLevelModel::from_file((dir / "missing.txt").string()), DecodeError);
}

// SPDX-License-Identifier: GPL-3.0-or-later
// The learned bar-phase choice: its weights file, the readings it scores, and that its score,
// not the hand rule, decides meter and phase when it is given.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "audio/test_signals.h"
#include "bar_analyzer.h"
#include "bar_phase_model.h"
#include "choreoseg/audio/analyze.h"
#include "audio/flat_onset_features.h"

using namespace choreoseg::audio;
using namespace choreoseg::test;

namespace {
constexpr double kBarModelFps = 100.0;
constexpr std::size_t kBarModelBeats = 40;

std::vector<double> bar_model_beats() {
    std::vector<double> b;
    for (std::size_t i = 0; i < kBarModelBeats; ++i) b.push_back(20.0 + 50.0 * static_cast<double>(i));
    return b;
}

// A learned downbeat curve that marks every `every`-th beat from `first`.
std::vector<float> bar_model_marks(const std::vector<double>& beats, std::size_t first, std::size_t every, std::size_t frames) {
    std::vector<float> a(frames, 0.05f);
    for (std::size_t i = first; i < beats.size(); i += every) a[static_cast<std::size_t>(beats[i])] = 0.9f;
    return a;
}

// A model with one weight set, the rest 0.
BarPhaseModel bar_model_only(const std::string& feature, double w) {
    std::string text = "choreoseg-bar-phase 1\nname test\n";
    for (auto n : kBarFeatureNames) text += std::string(n) + " " + (n == feature ? std::to_string(w) : "0") + "\n";
    return BarPhaseModel::from_text(text, "test.txt");
}
}  // namespace

TEST(BarPhaseModel, ShippedWeightsParse) {
    const auto m = BarPhaseModel::shipped();
    EXPECT_FALSE(m.name().empty());
}

TEST(BarPhaseModel, BadFilesNameTheFileAndLine) {
    auto what = [](const std::string& text) {
        try {
            BarPhaseModel::from_text(text, "m.txt");
        } catch (const DecodeError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(what("choreoseg-tempo-level 1\n"),
              "m.txt:1: not a bar-phase model (expected \"choreoseg-bar-phase 1\")");
    EXPECT_EQ(what("choreoseg-bar-phase 1\nname x\nkicks 1\n"), "m.txt:3: unknown feature 'kicks'");
    EXPECT_EQ(what("choreoseg-bar-phase 1\nkick 1\nkick 2\n"), "m.txt:3: feature 'kick' given twice");
    EXPECT_EQ(what("choreoseg-bar-phase 1\nkick one\n"), "m.txt:2: weight 'one' is not a number");
    EXPECT_EQ(what("choreoseg-bar-phase 1\nkick 1\n"), "m.txt: feature 'harmony' missing");
    try {
        BarPhaseModel::from_file("/nonexistent/bar9.txt");
        FAIL();
    } catch (const DecodeError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/bar9.txt: cannot read the bar-phase model");
    }
}

TEST(BarPhaseModel, EveryReadingOfBothMetersIsWeighedWithItsFeatures) {
    const auto beats = bar_model_beats();
    const std::size_t n = 2100;
    const auto f = flat_onset_features(n, kBarModelFps);
    const std::vector<float> nov(n, 1.0f);
    const auto learned = bar_model_marks(beats, 1, 4, n);
    const auto r = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, {}, &learned);
    std::set<std::pair<int, std::size_t>> seen;
    for (const auto& c : r.candidates) {
        seen.insert({c.meter, c.first_downbeat});
        ASSERT_EQ(c.features.size(), kBarFeatureCount);
        EXPECT_EQ(c.features[static_cast<std::size_t>(BarFeature::Triple)], c.meter == 3 ? 1.0 : 0.0);
    }
    EXPECT_EQ(seen, (std::set<std::pair<int, std::size_t>>{{4, 0}, {4, 1}, {4, 2}, {4, 3}, {3, 0}, {3, 1}, {3, 2}}));
    EXPECT_EQ(r.candidates.size(), 7u);
    // The marked phase has the largest learned contrast.
    const auto ld = static_cast<std::size_t>(BarFeature::LearnedDownbeat);
    for (const auto& c : r.candidates)
        if (!(c.meter == 4 && c.first_downbeat == 1)) {
            EXPECT_LT(c.features[ld], r.candidates[1].features[ld]);
        }
    // A given meter: only its readings.
    EXPECT_EQ(analyse_bars(beats, f, nov, 3, std::nullopt, {}, &learned).candidates.size(), 3u);
}

TEST(BarPhaseModel, ItsScoreDecidesMeterAndPhase) {
    const auto beats = bar_model_beats();
    const std::size_t n = 2100;
    const auto f = flat_onset_features(n, kBarModelFps);
    const std::vector<float> nov(n, 1.0f);
    const auto learned = bar_model_marks(beats, 2, 4, n);
    BarParams p;  // the hand rule does not read the learned cue at weight 0
    const auto rule = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned);
    const auto follows = bar_model_only("learned_downbeat", 1.0);
    p.model = &follows;
    const auto r = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned);
    EXPECT_EQ(r.meter, 4);
    EXPECT_EQ(r.first_downbeat, 2u);
    EXPECT_NE(rule.first_downbeat, 2u) << "the test needs a case the rule gets otherwise";
    const auto against = bar_model_only("learned_downbeat", -1.0);
    p.model = &against;
    EXPECT_NE(analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned).first_downbeat, 2u);
    const auto triple = bar_model_only("triple", 1.0);
    p.model = &triple;
    EXPECT_EQ(analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned).meter, 3);
}

TEST(BarPhaseModel, AMissingWeightsFileIsAnErrorNamingIt) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 9.5);
    s.duration_s = 10;
    const auto x = render_drums(s);
    AnalysisOptions o;
    o.bar_phase = BarPhase::Learned;
    o.bar_model = "/nonexistent/dir/bar7.txt";
    try {
        analyze_samples(x.data(), x.size(), s.rate, o, "drums.wav");
        FAIL() << "ran without its weights";
    } catch (const DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find("bar7.txt"), std::string::npos) << e.what();
    }
    o.bar_model.clear();  // the shipped weights
    const auto a = analyze_samples(x.data(), x.size(), s.rate, o, "drums.wav");
    EXPECT_EQ(a.grid.meter, 4);
    EXPECT_EQ(a.bar_candidates.size(), 7u);
}

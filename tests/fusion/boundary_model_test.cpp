// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "choreoseg/fusion/boundary_features.h"
#include "choreoseg/fusion/segmenter.h"
#include "fusion_fixtures.h"
#include "support/figure_sequence.h"

using namespace choreoseg;
using fusion::BoundaryCandidate;
using fusion::BoundaryFeature;
using fusion::BoundaryModel;
using test::accepted_beats;

namespace {
constexpr auto idx(BoundaryFeature f) { return static_cast<std::size_t>(f); }

BoundaryCandidate at(std::size_t beat, bool eight, bool bar, double repetition = 0.0) {
    BoundaryCandidate c;
    c.beat = beat;
    c.audio_time_s = 0.5 * static_cast<double>(beat);
    c.features[idx(BoundaryFeature::EightCount)] = eight ? 1.0 : 0.0;
    c.features[idx(BoundaryFeature::BarLine)] = bar ? 1.0 : 0.0;
    c.features[idx(BoundaryFeature::Repetition)] = repetition;
    return c;
}

// Every 8-count (z = +2), a bar line only with a strong repetition change (z = -2 + 5 r).
BoundaryModel hand_model() {
    BoundaryModel m;
    m.name = "hand";
    m.bias = -2.0;
    m.weights[idx(BoundaryFeature::EightCount)] = 4.0;
    m.weights[idx(BoundaryFeature::Repetition)] = 5.0;
    return m;
}


std::vector<BoundaryCandidate> eight_bars() {  // 4/4 bar lines 0..28, 8-counts on 0, 8, 16, 24
    std::vector<BoundaryCandidate> c;
    for (std::size_t b = 0; b <= 28; b += 4) c.push_back(at(b, b % 8 == 0, true, b == 12 ? 0.9 : 0.1));
    return c;
}

std::string write_temp(const std::string& name, const std::string& text) {
    const auto path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}
}  // namespace

TEST(BoundaryModel, ProbabilityIsTheLogisticOfTheWeightedFeaturesAndGap) {
    BoundaryModel m = hand_model();
    m.long_gap_weight = 1.0;
    m.short_gap_weight = -3.0;
    const auto x = at(8, true, true).features;
    EXPECT_NEAR(fusion::boundary_probability(m, x, 1.0), 1.0 / (1.0 + std::exp(-2.0)), 1e-12);
    EXPECT_NEAR(fusion::boundary_probability(m, x, 2.0), 1.0 / (1.0 + std::exp(-3.0)), 1e-12);  // >= 2 bars
    EXPECT_NEAR(fusion::boundary_probability(m, x, 0.5), 1.0 / (1.0 + std::exp(1.0)), 1e-12);   // < 1 bar
}

TEST(BoundaryModel, DecidesLeftToRightWithTheGapSinceTheLastAcceptedBoundary) {
    auto c = eight_bars();
    fusion::decide_boundaries(c, hand_model(), {});
    EXPECT_EQ(accepted_beats(c), (std::vector<std::size_t>{0, 8, 12, 16, 24}));
    EXPECT_DOUBLE_EQ(c[0].beats_since_boundary, fusion::kNoPreviousBoundaryBeats);
    EXPECT_DOUBLE_EQ(c[3].beats_since_boundary, 4.0);  // beat 12 after 8
    EXPECT_DOUBLE_EQ(c[5].beats_since_boundary, 4.0);  // beat 20 after 16
    EXPECT_DOUBLE_EQ(c[4].beats_since_boundary, 4.0);  // beat 16 after 12

    // With a bonus for a unit two bars long (due to end) and no 8-count weight, the choice at
    // each bar line depends on what was accepted before it: 12 gets in on its repetition
    // change, so 16 comes one bar after it and stays out, and 20 comes two bars after it.
    BoundaryModel due;
    due.bias = -3.0;
    due.weights[idx(BoundaryFeature::Repetition)] = 5.0;
    due.long_gap_weight = 3.5;
    auto d = eight_bars();
    fusion::decide_boundaries(d, due, {});
    EXPECT_EQ(accepted_beats(d), (std::vector<std::size_t>{0, 8, 12, 20, 28}));
}

TEST(BoundaryModel, MinConfidenceAndBoundaryCountTradePrecisionForRecall) {
    auto c = eight_bars();
    fusion::DecisionOptions strict;
    strict.min_confidence = 0.95;  // the 8-counts and beat 12 have z 2.5, p 0.924
    fusion::decide_boundaries(c, hand_model(), strict);
    EXPECT_TRUE(accepted_beats(c).empty());
    strict.min_confidence = 0.85;
    fusion::decide_boundaries(c, hand_model(), strict);
    EXPECT_EQ(accepted_beats(c), (std::vector<std::size_t>{0, 8, 12, 16, 24}));
    fusion::DecisionOptions loose;
    loose.min_confidence = 0.1;  // every bar line (z -1.5, p 0.182)
    fusion::decide_boundaries(c, hand_model(), loose);
    EXPECT_EQ(accepted_beats(c).size(), 8u);
    for (std::size_t want : {1u, 4u, 5u, 8u}) {
        fusion::DecisionOptions n;
        n.boundaries = static_cast<int>(want);
        fusion::decide_boundaries(c, hand_model(), n);
        // The counts on offer are 0, 5 and 8: the nearest reachable at or above the request.
        EXPECT_EQ(accepted_beats(c).size(), want <= 5u ? 5u : 8u) << want;
    }
}

TEST(BoundaryModel, NoBoundarySoonerThanMinSegmentBeats) {
    std::vector<BoundaryCandidate> c{at(8, true, true), at(9, false, false, 1.0), at(10, false, false, 1.0)};
    fusion::DecisionOptions o;
    o.min_segment_beats = 2.0;
    fusion::decide_boundaries(c, hand_model(), o);
    EXPECT_EQ(accepted_beats(c), (std::vector<std::size_t>{8, 10}));
    EXPECT_GT(c[1].probability, 0.5);  // it was likely, but one beat after 8
}

TEST(BoundaryModel, ReadsAModelFileAndNamesTheFileOnErrors) {
    std::string weights;
    for (const auto& n : fusion::boundary_feature_names())
        weights += (weights.empty() ? "\"" : ", \"") + std::string(n) + "\": " + (n == "repetition" ? "2.5" : "0");
    const auto good = write_temp("choreoseg-bm-good.json", "{\"name\": \"t\", \"bias\": -1.5, \"long_gap\": 0.5, "
                                                            "\"short_gap\": -2, \"threshold\": 0.4, \"weights\": {" +
                                                                weights + "}}");
    const BoundaryModel m = fusion::read_boundary_model(good);
    EXPECT_EQ(m.name, "t");
    EXPECT_DOUBLE_EQ(m.bias, -1.5);
    EXPECT_DOUBLE_EQ(m.weights[idx(BoundaryFeature::Repetition)], 2.5);
    EXPECT_DOUBLE_EQ(m.long_gap_weight, 0.5);
    EXPECT_DOUBLE_EQ(m.short_gap_weight, -2.0);
    EXPECT_DOUBLE_EQ(m.threshold, 0.4);

    const auto missing = write_temp("choreoseg-bm-missing.json",
                                    "{\"bias\": 0, \"long_gap\": 0, \"short_gap\": 0, \"threshold\": 0.5, "
                                    "\"weights\": {\"eight_count\": 1}}");
    try {
        fusion::read_boundary_model(missing);
        FAIL() << "a model without every feature was read";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("bar_line"), std::string::npos);
    }
    const auto extra = write_temp("choreoseg-bm-extra.json", "{\"bias\": 0, \"long_gap\": 0, \"short_gap\": 0, "
                                                              "\"threshold\": 0.5, \"weights\": {" + weights +
                                                                  ", \"tempo\": 1}}");
    EXPECT_THROW(fusion::read_boundary_model(extra), std::invalid_argument);
    EXPECT_THROW(fusion::read_boundary_model(write_temp("choreoseg-bm-bad.json", "[1, 2")), std::invalid_argument);
    EXPECT_THROW(fusion::read_boundary_model("/nonexistent/model.json"), std::invalid_argument);
}

TEST(BoundaryFeatures, CandidatesAreTheBarLinesAndTheCuesOffThem) {
    const auto g = test::grid_120(80);  // 8-counts on 0, 8, ...; phrases (4 eight-counts) on 0, 32, 64
    const fusion::Timeline tl{100.0, 2001, 0.0};  // beats 0..40 inside the take
    fusion::BoundaryEvidence ev;
    ev.cues = {{g.beats[10], 10, {fusion::BoundarySource::Symmetry}},
               {g.beats[20], 20, {fusion::BoundarySource::Footstep}},
               {g.beats[60], 60, {fusion::BoundarySource::Footstep}}};  // outside the take
    ev.symmetry = {{10, 90.0}, {10, 45.0}};
    ev.stretch_start_beats = {20};
    ev.repetition.assign(g.beats.size(), 0.2);
    ev.repetition[20] = 0.8;
    const auto c = fusion::boundary_candidates(g, tl, {}, ev);
    std::vector<std::size_t> beats;
    for (const auto& x : c) beats.push_back(x.beat);
    EXPECT_EQ(beats, (std::vector<std::size_t>{0, 4, 8, 10, 12, 16, 20, 24, 28, 32, 36, 40}));
    auto f = [&](std::size_t beat, BoundaryFeature k) {
        for (const auto& x : c)
            if (x.beat == beat) return x.features[idx(k)];
        return -1.0;
    };
    EXPECT_EQ(f(8, BoundaryFeature::EightCount), 1.0);
    EXPECT_EQ(f(12, BoundaryFeature::EightCount), 0.0);
    EXPECT_EQ(f(12, BoundaryFeature::BarLine), 1.0);
    EXPECT_EQ(f(10, BoundaryFeature::BarLine), 0.0);
    EXPECT_EQ(f(0, BoundaryFeature::PhraseStart), 1.0);
    EXPECT_EQ(f(32, BoundaryFeature::PhraseStart), 1.0);
    EXPECT_EQ(f(16, BoundaryFeature::PhraseStart), 0.0);
    EXPECT_EQ(f(28, BoundaryFeature::PhraseLastBar), 1.0);
    EXPECT_EQ(f(24, BoundaryFeature::PhraseLastBar), 0.0);
    EXPECT_EQ(f(12, BoundaryFeature::PhraseLastBar), 0.0);
    EXPECT_EQ(f(10, BoundaryFeature::Symmetry), 1.0);
    EXPECT_DOUBLE_EQ(f(10, BoundaryFeature::SymmetryStrength), 0.5);  // the stronger of two, / 180
    EXPECT_EQ(f(20, BoundaryFeature::FootstepRule), 1.0);
    EXPECT_EQ(f(20, BoundaryFeature::Footstep), 1.0);
    EXPECT_EQ(f(10, BoundaryFeature::Footstep), 0.0);
    EXPECT_DOUBLE_EQ(f(20, BoundaryFeature::Repetition), 0.8);
    EXPECT_EQ(f(20, BoundaryFeature::TripleMeter), 0.0);
    EXPECT_EQ(f(20, BoundaryFeature::PoseChange), 0.0);  // no shape track
}

TEST(BoundaryFeatures, PoseChangePeaksWhereTheFigureChanges) {
    const auto g = test::grid_120(40);
    // One pose drifting slowly for 12 beats, then a jump to another: 50 frames a beat at 100 fps.
    motion::ShapeTrack shape;
    shape.fps = 100.0;
    shape.positions = Eigen::MatrixXf::Zero(1201, 6);
    for (Eigen::Index f = 0; f < 1201; ++f)
        shape.positions(f, 0) = 0.001f * static_cast<float>(f) + (f >= 600 ? 1.0f : 0.0f);
    const fusion::Timeline tl{100.0, shape.frame_count(), 0.0};
    const auto ch = fusion::pose_and_speed_change(g, tl, shape, 2);
    ASSERT_EQ(ch.pose.size(), g.beats.size());
    EXPECT_LT(ch.pose[0], 0.0);   // a take edge: nothing before it
    EXPECT_LT(ch.pose[30], 0.0);  // outside the take
    std::size_t best = 0;
    for (std::size_t b = 0; b < ch.pose.size(); ++b)
        if (ch.pose[b] > ch.pose[best]) best = b;
    EXPECT_EQ(best, 12u);
    EXPECT_GT(ch.pose[12], 1.5);  // well above the take's median change (1)
}

TEST(Segment, LearnedOkadaGivesEveryBoundaryAConfidenceAndListsItsCandidates) {
    const auto g = test::grid_120(40);
    auto mc = test::empty_candidates(1201);
    mc.shape = test::figure_sequence("ABCADB", 4, 50);
    const fusion::Timeline tl{100.0, mc.shape.frame_count(), 0.0};
    fusion::SegmentParams p;
    p.boundary_model = hand_model();
    const auto s = fusion::segment(g, mc, tl, fusion::Method::Okada, p);
    ASSERT_FALSE(s.boundaries.empty());
    for (const auto& b : s.boundaries) {
        ASSERT_TRUE(b.confidence);
        EXPECT_GE(*b.confidence, p.boundary_model.threshold);
    }
    // Bar lines 0..24 inside the 24-beat take, each weighed once; the boundaries are the accepted ones.
    ASSERT_EQ(s.candidates.size(), 7u);
    std::size_t n = 0;
    for (const auto& c : s.candidates) n += c.accepted;
    EXPECT_EQ(n, s.boundaries.size());
    // The repetition edges 4 and 20 (mid-8-count bar lines) get in on the repetition change alone.
    EXPECT_EQ(test::beat_indices(s.boundaries), (std::vector<std::size_t>{0, 4, 8, 16, 20, 24}));
    EXPECT_TRUE(test::has(s.boundaries[1], fusion::BoundarySource::Repetition));
    // The rules give no confidence.
    p.learned_decision = false;
    for (const auto& b : fusion::segment(g, mc, tl, fusion::Method::Okada, p).boundaries) EXPECT_FALSE(b.confidence);
}

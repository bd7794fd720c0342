// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary_sequence.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "choreoseg/fusion/boundary_model.h"
#include "fusion_fixtures.h"

using namespace choreoseg;
using fusion::BoundaryCandidate;
using fusion::BoundaryFeature;
using fusion::BoundaryModel;
using test::accepted_beats;

namespace {
constexpr auto feature_index(BoundaryFeature f) { return static_cast<std::size_t>(f); }

// 4/4 bar lines 0, 4, ..., 32 (8-counts on 0, 8, 16, 24, 32); the bar line at 12 carries a
// repetition change `change_at_12`.
std::vector<BoundaryCandidate> bar_lines_with_change_at_12(double change_at_12) {
    std::vector<BoundaryCandidate> c;
    for (std::size_t b = 0; b <= 32; b += 4) {
        BoundaryCandidate x;
        x.beat = b;
        x.audio_time_s = 0.5 * static_cast<double>(b);
        x.features[feature_index(BoundaryFeature::EightCount)] = b % 8 == 0 ? 1.0 : 0.0;
        x.features[feature_index(BoundaryFeature::BarLine)] = 1.0;
        x.features[feature_index(BoundaryFeature::Repetition)] = b == 12 ? change_at_12 : 0.0;
        c.push_back(x);
    }
    return c;
}

// Log-odds +4 on an 8-count, -4 + 5 r on another bar line (r its repetition change); no gap terms.
BoundaryModel eight_count_model() {
    BoundaryModel m;
    m.bias = -4.0;
    m.weights[feature_index(BoundaryFeature::EightCount)] = 8.0;
    m.weights[feature_index(BoundaryFeature::Repetition)] = 5.0;
    m.threshold = 0.5;
    return m;
}

// Two-bar units likely (+1), one-bar units unlikely (-2), everything else -1, at every phase.
fusion::UnitLengthLogPrior two_bar_prior() {
    fusion::UnitLengthLogPrior lp{};
    for (auto& row : lp) {
        row.fill(-1.0);
        row[2] = -2.0;  // 4 beats
        row[4] = 1.0;   // 8 beats
    }
    return lp;
}

BoundaryModel whole_take(BoundaryModel m, double prior_weight) {
    m.whole_take = true;
    m.sequence.weight = prior_weight;
    m.sequence.by_meter[4] = two_bar_prior();
    return m;
}


std::string write_sequence_model(const std::string& name, const std::string& decoder_fields) {
    std::string weights;
    for (const auto& n : fusion::boundary_feature_names())
        weights += (weights.empty() ? "\"" : ", \"") + std::string(n) + "\": 0";
    const auto path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << "{\"bias\": 0, \"long_gap\": 0, \"short_gap\": 0, \"threshold\": 0.5, \"weights\": {"
                        << weights << "}" << decoder_fields << "}";
    return path;
}
}  // namespace

TEST(BoundarySequence, LengthBinsAreHalfBarsAndPhasesHalfBarsIntoTheEightCount) {
    EXPECT_EQ(fusion::unit_length_bin(4.0, 4), 2u);
    EXPECT_EQ(fusion::unit_length_bin(2.0, 4), 1u);
    EXPECT_EQ(fusion::unit_length_bin(5.0, 4), 3u);   // 2.5 half bars rounds up
    EXPECT_EQ(fusion::unit_length_bin(3.0, 3), 2u);   // one waltz bar
    EXPECT_EQ(fusion::unit_length_bin(1.0, 4), 1u);   // nothing is shorter than the first bin
    EXPECT_EQ(fusion::unit_length_bin(64.0, 4), fusion::kMaxUnitHalfBars);  // long units share the last
    EXPECT_EQ(fusion::eight_count_phase(8, 0, 4), 0u);
    EXPECT_EQ(fusion::eight_count_phase(12, 0, 4), 2u);  // the mid-8-count bar line
    EXPECT_EQ(fusion::eight_count_phase(14, 0, 4), 3u);  // half way through that bar
    EXPECT_EQ(fusion::eight_count_phase(13, 1, 4), 2u);  // 8-counts on 1, 9, 17, ...
    EXPECT_EQ(fusion::eight_count_phase(3, 0, 3), 2u);   // a waltz's second bar
    EXPECT_EQ(fusion::eight_count_phase(6, 0, 3), 0u);
}

TEST(BoundarySequence, TheLengthPriorOverridesAWeakSpuriousCandidate) {
    // Beat 12 has log-odds +0.2: left to right it becomes a boundary.
    auto greedy = bar_lines_with_change_at_12(0.84);
    fusion::decide_boundaries(greedy, eight_count_model(), {});
    EXPECT_EQ(accepted_beats(greedy), (std::vector<std::size_t>{0, 8, 12, 16, 24, 32}));
    // The whole take weighs it against the two one-bar units it would make (8 -> 12 -> 16):
    // 0.2 + 2 x (-2) against one two-bar unit (+1).
    auto c = bar_lines_with_change_at_12(0.84);
    fusion::decide_boundaries(c, whole_take(eight_count_model(), 1.0), {});
    EXPECT_EQ(accepted_beats(c), (std::vector<std::size_t>{0, 8, 16, 24, 32}));
    EXPECT_GT(c[3].probability, 0.5);  // it was likely on its own, and reported so
    EXPECT_DOUBLE_EQ(c[4].beats_since_boundary, 8.0);  // beat 16 after 8
}

TEST(BoundarySequence, ACandidateWithStrongEvidenceStillWins) {
    // Log-odds +6 at beat 12 outweigh the prior's cost of two one-bar units (-5).
    auto c = bar_lines_with_change_at_12(2.0);
    fusion::decide_boundaries(c, whole_take(eight_count_model(), 1.0), {});
    EXPECT_EQ(accepted_beats(c), (std::vector<std::size_t>{0, 8, 12, 16, 24, 32}));
    // A heavier prior turns it down again: at weight 2, 26 + 2 x (-1) against 20 + 2 x 4.
    auto heavy = bar_lines_with_change_at_12(2.0);
    fusion::decide_boundaries(heavy, whole_take(eight_count_model(), 2.0), {});
    EXPECT_EQ(accepted_beats(heavy), (std::vector<std::size_t>{0, 8, 16, 24, 32}));
}

TEST(BoundarySequence, WithoutAPriorEachCandidateStandsOnItsOwnLogOdds) {
    for (double change : {0.5, 0.84, 2.0}) {
        auto greedy = bar_lines_with_change_at_12(change);
        fusion::decide_boundaries(greedy, eight_count_model(), {});
        auto c = bar_lines_with_change_at_12(change);
        fusion::decide_boundaries(c, whole_take(eight_count_model(), 0.0), {});
        EXPECT_EQ(accepted_beats(c), accepted_beats(greedy)) << change;
    }
    // A meter the prior does not cover decodes without it.
    auto waltz = bar_lines_with_change_at_12(0.84);
    fusion::DecisionOptions three;
    three.meter = 3;
    fusion::decide_boundaries(waltz, whole_take(eight_count_model(), 5.0), three);
    EXPECT_EQ(accepted_beats(waltz), (std::vector<std::size_t>{0, 8, 12, 16, 24, 32}));
}

TEST(BoundarySequence, NoUnitShorterThanMinSegmentBeatsAndAHigherThresholdCutsFewer) {
    // Two strong candidates one beat apart: only one of them.
    auto c = bar_lines_with_change_at_12(2.0);
    BoundaryCandidate next = c[3];
    next.beat = 13;
    c.insert(c.begin() + 4, next);
    fusion::decide_boundaries(c, whole_take(eight_count_model(), 0.0), {});
    const auto got = accepted_beats(c);
    EXPECT_EQ(std::count(got.begin(), got.end(), 12u) + std::count(got.begin(), got.end(), 13u), 1);
    // Every candidate's log-odds are counted against the threshold's: at 0.999 (log-odds 6.9)
    // nothing is worth a boundary.
    auto strict = bar_lines_with_change_at_12(2.0);
    fusion::DecisionOptions o;
    o.min_confidence = 0.999;
    fusion::decide_boundaries(strict, whole_take(eight_count_model(), 0.0), o);
    EXPECT_TRUE(accepted_beats(strict).empty());
}

TEST(BoundarySequence, ReadsTheDecoderFromAModelFileAndNamesTheFileOnErrors) {
    std::string rows = "[";
    for (std::size_t r = 0; r < fusion::kEightCountHalfBars; ++r)
        rows += std::string(r ? ", " : "") + "[0, -1, -2, -1, 1, -1, -1, -1, -1.5]";
    rows += "]";
    const auto good = write_sequence_model(
        "choreoseg-bs-good.json", ", \"decoder\": \"whole_take\", \"length_prior_weight\": 0.5, "
                                  "\"length_log_prior\": {\"4\": " + rows + "}");
    const BoundaryModel m = fusion::read_boundary_model(good);
    EXPECT_TRUE(m.whole_take);
    EXPECT_DOUBLE_EQ(m.sequence.weight, 0.5);
    ASSERT_EQ(m.sequence.by_meter.count(4), 1u);
    EXPECT_DOUBLE_EQ(m.sequence.by_meter.at(4)[3][8], -1.5);
    EXPECT_DOUBLE_EQ(m.sequence.by_meter.at(4)[0][4], 1.0);
    EXPECT_FALSE(fusion::read_boundary_model(write_sequence_model("choreoseg-bs-plain.json", "")).whole_take);

    const auto short_row = write_sequence_model(
        "choreoseg-bs-short.json", ", \"decoder\": \"whole_take\", \"length_prior_weight\": 0.5, "
                                   "\"length_log_prior\": {\"4\": [[0, 1], [0, 1], [0, 1], [0, 1]]}");
    try {
        fusion::read_boundary_model(short_row);
        FAIL() << "a short prior row was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(short_row), std::string::npos) << e.what();
    }
    EXPECT_THROW(fusion::read_boundary_model(write_sequence_model("choreoseg-bs-dec.json", ", \"decoder\": \"viterbi\"")),
                 std::invalid_argument);
    EXPECT_THROW(fusion::read_boundary_model(write_sequence_model(
                     "choreoseg-bs-noprior.json", ", \"decoder\": \"whole_take\", \"length_prior_weight\": 1")),
                 std::invalid_argument);
    EXPECT_THROW(fusion::read_boundary_model(write_sequence_model(
                     "choreoseg-bs-meter.json", ", \"decoder\": \"whole_take\", \"length_prior_weight\": 1, "
                                                "\"length_log_prior\": {\"7\": " + rows + "}")),
                 std::invalid_argument);
}

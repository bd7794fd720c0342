// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/repetition.h"

#include <gtest/gtest.h>

#include <cmath>

#include "choreoseg/motion/shape_track.h"
#include "support/figure_sequence.h"

using namespace choreoseg;

namespace {
constexpr int kFramesPerBeat = 10;

std::vector<double> beat_frames(std::size_t beats, double first = 0.0) {
    std::vector<double> out;
    for (std::size_t i = 0; i < beats; ++i) out.push_back(first + kFramesPerBeat * static_cast<double>(i));
    return out;
}
}  // namespace

// A B C A D B, four beats each: figure A comes back at beat 12 and B at beat 20, each in a new
// context. Where a repeat begins or ends against its first appearance (beats 4, 16 and 20),
// the change is high; inside a repeated figure it is nil.
TEST(Repetition, EdgesOfRepeatedFiguresScoreHighAndTheirInsidesDoNot) {
    const auto shape = test::figure_sequence("ABCADB", 4, kFramesPerBeat);
    const auto change = motion::repetition_change(shape, beat_frames(24));
    ASSERT_EQ(change.size(), 24u);
    // Inside a figure some unrelated partner still changes a little (0.2-0.25 here); the
    // edges stand three times higher.
    for (std::size_t b : {4u, 16u, 20u}) EXPECT_GT(change[b], 0.65) << "beat " << b;
    for (std::size_t b : {1u, 2u, 3u, 13u, 14u, 15u, 21u, 22u, 23u}) EXPECT_LT(change[b], 0.3) << "beat " << b;
    EXPECT_EQ(change[0], 0.0);
    for (double c : change) {
        EXPECT_GE(c, 0.0);
        EXPECT_LE(c, 1.0);
    }
}

// Nothing comes back: a figure danced only once has no partner to change against.
TEST(Repetition, ADanceWithoutRepeatsHasNoEdges) {
    const auto shape = test::figure_sequence("ABCDEF", 4, kFramesPerBeat);
    const auto change = motion::repetition_change(shape, beat_frames(24));
    for (std::size_t b = 0; b < change.size(); ++b) EXPECT_LT(change[b], 0.5) << "beat " << b;
}

// A repeat nearer than min_lag_beats is the dance's own pulse, not a figure danced again.
TEST(Repetition, RepeatsNearerThanTheMinimumLagDoNotCount) {
    const auto shape = test::figure_sequence("ABACAD", 4, kFramesPerBeat);  // A every 8 beats
    motion::RepetitionParams p;
    const auto seen = motion::repetition_change(shape, beat_frames(24), p);
    p.min_lag_beats = 9.0;  // now A's recurrences 8 beats apart are too near; 16 apart still count
    const auto far = motion::repetition_change(shape, beat_frames(24), p);
    // Beat 12: the second A gives way to C, against A giving way to B at beat 4 (8 beats away).
    EXPECT_GT(seen[12], 0.65);
    EXPECT_GT(far[20], 0.65);  // A D against A B (beats 20 and 4, 16 apart)
    EXPECT_LT(far[12], seen[12]);
}

TEST(Repetition, AFrozenOrTooShortTakeScoresZeroEverywhere) {
    motion::ShapeTrack still;
    still.positions = Eigen::MatrixXf::Constant(300, 6, 0.5f);
    for (double c : motion::repetition_change(still, beat_frames(24))) EXPECT_EQ(c, 0.0);
    const auto shape = test::figure_sequence("ABA", 2, kFramesPerBeat);
    for (double c : motion::repetition_change(shape, beat_frames(6))) EXPECT_EQ(c, 0.0);  // < min lag + 2 beats
    EXPECT_TRUE(motion::repetition_change(shape, {}).empty());
}

// The beats are where the caller says: the same dance shifted by 7 frames, with the beats
// shifted alike, gives the same changes.
TEST(Repetition, FollowsTheBeatFramesGiven) {
    const auto shape = test::figure_sequence("ABCADB", 4, kFramesPerBeat);
    motion::ShapeTrack shifted = shape;
    shifted.positions.resize(shape.positions.rows() + 7, shape.positions.cols());
    shifted.positions.topRows(7).rowwise() = shape.positions.row(0);
    shifted.positions.bottomRows(shape.positions.rows()) = shape.positions;
    const auto a = motion::repetition_change(shape, beat_frames(24));
    const auto b = motion::repetition_change(shifted, beat_frames(24, 7.0));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << "beat " << i;
}

// A long take (1600 beats: the median is taken from a sample of rows) reads its edges as a
// short one does.
TEST(Repetition, ALongTakeFindsTheSameEdges) {
    std::string figures = "ABCADB";
    while (figures.size() < 400) figures += "EFGHIJKLMN"[figures.size() % 10];
    const auto shape = test::figure_sequence(figures, 4, kFramesPerBeat);
    const auto change = motion::repetition_change(shape, beat_frames(4 * figures.size()));
    for (std::size_t b : {4u, 16u, 20u}) EXPECT_GT(change[b], 0.65) << "beat " << b;
    for (std::size_t b : {13u, 14u, 15u}) EXPECT_LT(change[b], 0.3) << "beat " << b;
}

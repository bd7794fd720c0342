// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/eval/boundary_metrics.h"

using namespace choreoseg;

TEST(BoundaryScore, OneToOneMatching) {
    // Two predictions near one truth: only one counts.
    const auto s = fusion::score_boundaries({1.0, 5.0}, {0.9, 1.1, 5.2}, 0.25);
    EXPECT_EQ(s.matched, 2u);
    EXPECT_DOUBLE_EQ(s.precision, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(s.recall, 1.0);
    EXPECT_DOUBLE_EQ(s.f1, 0.8);
}

TEST(BoundaryScore, MatchingIsMaximumNotGreedy) {
    // Greedy nearest-first would pair truth 1.0 with 1.2 and leave truth 1.4 alone.
    const auto s = fusion::score_boundaries({1.0, 1.4}, {0.8, 1.2}, 0.25);
    EXPECT_EQ(s.matched, 2u);
    EXPECT_DOUBLE_EQ(s.f1, 1.0);
}

TEST(BoundaryScore, ToleranceIsInclusiveAndStrict) {
    EXPECT_EQ(fusion::score_boundaries({1.0}, {1.25}, 0.25).matched, 1u);
    EXPECT_EQ(fusion::score_boundaries({1.0}, {1.26}, 0.25).matched, 0u);
}

TEST(BoundaryScore, EmptyListsScoreZero) {
    const auto s = fusion::score_boundaries({1.0}, {}, 0.5);
    EXPECT_EQ(s.precision, 0.0);
    EXPECT_EQ(s.recall, 0.0);
    EXPECT_EQ(s.f1, 0.0);
}

TEST(BoundaryScore, BeatTolerancesFollowTheLocalPeriod) {
    audio::BeatGrid grid;
    grid.beats = {0.0, 0.5, 1.0, 2.0, 3.0};  // 120 bpm, then 60 bpm
    const auto tol = fusion::beat_tolerances_s(grid, {0.5, 3.0}, 0.5);
    EXPECT_DOUBLE_EQ(tol[0], 0.25);
    EXPECT_DOUBLE_EQ(tol[1], 0.5);
    EXPECT_THROW(fusion::beat_tolerances_s(audio::BeatGrid{}, {1.0}, 0.5), std::invalid_argument);
    EXPECT_THROW(fusion::score_boundaries({1.0}, {1.0}, std::vector<double>{}),
                 std::invalid_argument);
}

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/audio/bpm_check.h"

#include <gtest/gtest.h>

using namespace choreoseg::audio;

TEST(BpmCheck, RelationsOfTheEstimateToTheManualValue) {
    EXPECT_EQ(check_bpm(120, 121).relation, BpmRelation::Same);
    EXPECT_TRUE(check_bpm(120, 121).agrees);
    EXPECT_EQ(check_bpm(120, 240).relation, BpmRelation::Double);
    EXPECT_EQ(check_bpm(120, 60.5).relation, BpmRelation::Half);
    EXPECT_EQ(check_bpm(120, 180).relation, BpmRelation::ThreeHalves);
    EXPECT_EQ(check_bpm(120, 80).relation, BpmRelation::TwoThirds);
    EXPECT_EQ(check_bpm(120, 100).relation, BpmRelation::Other);
    EXPECT_FALSE(check_bpm(120, 240).agrees);
    EXPECT_DOUBLE_EQ(check_bpm(120, 240).ratio, 2.0);
}

TEST(BpmCheck, ToleranceIsInPercent) {
    EXPECT_FALSE(check_bpm(120, 123).agrees);  // 2.5% off, default 2%
    EXPECT_TRUE(check_bpm(120, 123, 3.0).agrees);
    EXPECT_EQ(check_bpm(100, 205, 2.0).relation, BpmRelation::Other);
    EXPECT_EQ(check_bpm(100, 205, 3.0).relation, BpmRelation::Double);
}

TEST(BpmCheck, NoEstimateNeverAgrees) {
    const auto c = check_bpm(120, 0);
    EXPECT_FALSE(c.agrees);
    EXPECT_EQ(c.relation, BpmRelation::Other);
    EXPECT_STREQ(to_string(BpmRelation::ThreeHalves), "three_halves");
    EXPECT_STREQ(to_string(BpmRelation::TwoThirds), "two_thirds");
}

TEST(BpmCheck, AnotherProbableLevelOfTheMusicAgrees) {
    // Heard at 240 (a fast swing counted in eighths); the music also supports 120.
    const std::vector<TempoLevel> levels = {{240.0, 0.7}, {120.5, 0.25}, {160.0, 0.05}};
    const auto c = check_bpm(120, 240, 2.0, levels, 0.1);
    EXPECT_TRUE(c.agrees);
    EXPECT_EQ(c.relation, BpmRelation::Same);
    EXPECT_DOUBLE_EQ(c.estimated_bpm, 120.5);
    EXPECT_NEAR(c.ratio, 120.5 / 120, 1e-12);
    // A level below the probability floor does not: 160 is 3:2 of the given 106.7, and 4:3 of
    // 120 is no relation at all.
    EXPECT_EQ(check_bpm(106.7, 240, 2.0, levels, 0.1).relation, BpmRelation::Other);
    EXPECT_FALSE(check_bpm(160, 240, 2.0, levels, 0.1).agrees);
    EXPECT_TRUE(check_bpm(160, 240, 2.0, levels, 0.05).agrees);
    // The tolerance applies to levels too.
    EXPECT_FALSE(check_bpm(117, 240, 2.0, levels, 0.1).agrees);
    // Without levels, the relation is read from the estimate alone.
    EXPECT_EQ(check_bpm(120, 240).relation, BpmRelation::Double);
}

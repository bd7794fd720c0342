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

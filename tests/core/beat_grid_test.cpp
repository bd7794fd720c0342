// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/core/beat_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <stdexcept>

using choreoseg::audio::BeatGrid;
using choreoseg::audio::make_manual_grid;
using choreoseg::audio::ManualGridSpec;

TEST(ManualGrid, BeatsFollowTheTempoFromTheFirstBeat) {
    ManualGridSpec spec;
    spec.bpm = 120.0;
    spec.first_beat_s = 0.25;
    spec.end_s = 10.0;
    const BeatGrid g = make_manual_grid(spec);
    ASSERT_EQ(g.beats.size(), 20u);  // 0.25, 0.75, ... 9.75
    for (std::size_t i = 0; i < g.beats.size(); ++i) EXPECT_NEAR(g.beats[i], 0.25 + 0.5 * i, 1e-12);
    ASSERT_TRUE(g.tempo.has_value());
    EXPECT_DOUBLE_EQ(g.tempo->bpm, 120.0);
    EXPECT_NO_THROW(g.validate());
}

TEST(ManualGrid, DownbeatsEveryBarAndEightCountsEveryTwoBars) {
    ManualGridSpec spec;
    spec.bpm = 100.0;
    spec.first_beat_s = 1.0;
    spec.end_s = 30.0;
    const BeatGrid g = make_manual_grid(spec);
    const auto db = g.downbeat_times();
    const auto ec = g.eight_count_times();
    ASSERT_GE(db.size(), 4u);
    EXPECT_NEAR(db[0], 1.0, 1e-12);
    EXPECT_NEAR(db[1] - db[0], 4 * 0.6, 1e-9);
    ASSERT_GE(ec.size(), 2u);
    EXPECT_NEAR(ec[0], 1.0, 1e-12);
    EXPECT_NEAR(ec[1] - ec[0], 8 * 0.6, 1e-9);
}

TEST(ManualGrid, FirstDownbeatLaterThanFirstBeatSetsThePhase) {
    ManualGridSpec spec;
    spec.bpm = 120.0;
    spec.first_beat_s = 0.0;
    spec.first_downbeat_s = 1.5;  // the 4th beat
    spec.end_s = 20.0;
    const BeatGrid g = make_manual_grid(spec);
    EXPECT_EQ(g.downbeat_indices.front(), 3u);
    EXPECT_EQ(g.eight_count_indices.front(), 3u);
    const auto pos = g.bar_positions();
    EXPECT_EQ(pos[0], 2);  // pickup beats count back from the downbeat
    EXPECT_EQ(pos[2], 4);
    EXPECT_EQ(pos[3], 1);
    EXPECT_EQ(pos[4], 2);
}

TEST(PinEightCount, TheBeatNearestCountOneStartsAnEightCount) {
    ManualGridSpec spec;
    spec.bpm = 120.0;
    spec.end_s = 20.0;
    BeatGrid g = make_manual_grid(spec);  // 8-counts on beats 0, 8, 16...
    const auto beats = g.beats;
    pin_eight_count(g, 6.6);  // nearest beat: 13 (6.5 s)
    EXPECT_EQ(g.beats, beats);
    EXPECT_EQ(g.meter, 4);
    EXPECT_EQ(g.downbeat_indices.front(), 1u);
    EXPECT_EQ(g.eight_count_indices.front(), 5u);
    EXPECT_TRUE(std::binary_search(g.eight_count_indices.begin(), g.eight_count_indices.end(), 13u));
    EXPECT_FALSE(std::binary_search(g.eight_count_indices.begin(), g.eight_count_indices.end(), 9u));
    EXPECT_NO_THROW(g.validate());
}

TEST(ManualGrid, ThreeFourMeter) {
    ManualGridSpec spec;
    spec.bpm = 90.0;
    spec.meter = 3;
    spec.end_s = 12.0;
    const BeatGrid g = make_manual_grid(spec);
    ASSERT_GE(g.downbeat_indices.size(), 3u);
    EXPECT_EQ(g.downbeat_indices[1] - g.downbeat_indices[0], 3u);
    EXPECT_EQ(g.eight_count_indices[1] - g.eight_count_indices[0], 6u);
}

TEST(ManualGrid, RejectsNonsense) {
    ManualGridSpec spec;
    spec.bpm = 0.0;
    EXPECT_THROW(make_manual_grid(spec), std::invalid_argument);
    spec.bpm = 120.0;
    spec.meter = 0;
    EXPECT_THROW(make_manual_grid(spec), std::invalid_argument);
}

TEST(BeatGrid, NearestBeatAndPeriod) {
    BeatGrid g;
    g.beats = {1.0, 1.5, 2.0, 3.0};
    EXPECT_FALSE(BeatGrid{}.nearest_beat(1.0).has_value());
    EXPECT_EQ(*g.nearest_beat(-5.0), 0u);
    EXPECT_EQ(*g.nearest_beat(1.2), 0u);
    EXPECT_EQ(*g.nearest_beat(1.3), 1u);
    EXPECT_EQ(*g.nearest_beat(2.6), 3u);
    EXPECT_EQ(*g.nearest_beat(99.0), 3u);
    EXPECT_NEAR(*g.beat_period_at(1.0), 0.5, 1e-12);
    EXPECT_NEAR(*g.beat_period_at(2.0), 0.75, 1e-12);
    EXPECT_NEAR(*g.beat_period_at(3.0), 1.0, 1e-12);
}

TEST(BeatGrid, ValidateCatchesBrokenInvariants) {
    BeatGrid g;
    g.beats = {1.0, 0.5};
    EXPECT_THROW(g.validate(), std::invalid_argument);
    g.beats = {0.5, 1.0, 1.5};
    g.downbeat_indices = {0};
    g.eight_count_indices = {1};  // not a downbeat
    EXPECT_THROW(g.validate(), std::invalid_argument);
    g.eight_count_indices = {0};
    EXPECT_NO_THROW(g.validate());
    g.downbeat_indices = {5};
    EXPECT_THROW(g.validate(), std::invalid_argument);
}

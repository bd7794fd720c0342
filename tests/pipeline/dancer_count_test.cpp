// SPDX-License-Identifier: GPL-3.0-or-later
// Counting the heard grid as the dancer does: the tempo level from the sync ratio, and the
// 8-count phase moved onto the dancer's count one (dancer_count.h), on grids built by hand.
#include "choreoseg/pipeline/dancer_count.h"

#include <gtest/gtest.h>

#include <cmath>

namespace choreoseg::pipeline {
namespace {

audio::BeatGrid grid_120(double first_beat_s, std::size_t n, int meter, std::size_t eight_count_phase_beats) {
    audio::BeatGrid g;
    g.tempo = audio::Tempo{120.0, 1.0};
    g.meter = meter;
    for (std::size_t k = 0; k < n; ++k) g.beats.push_back(first_beat_s + 0.5 * static_cast<double>(k));
    audio::assign_downbeats(g, eight_count_phase_beats % static_cast<std::size_t>(meter));
    audio::assign_eight_counts(g, (eight_count_phase_beats / static_cast<std::size_t>(meter)) % 2);
    return g;
}

constexpr double kTolerance = 0.15;  // beats: SyncParams::on_beat_tolerance_beats

fusion::GridSync sync_with_ratio(double ratio) {
    fusion::GridSync s;
    s.motion_bpm = 120.0 * ratio;
    s.audio_bpm = 120.0;
    s.ratio = ratio;
    return s;
}

TEST(DancerTempoLevel, NamesHalfSameOrDoubleWithinTheTolerance) {
    EXPECT_EQ(dancer_tempo_level(sync_with_ratio(0.5), 0.02), 0.5);
    EXPECT_EQ(dancer_tempo_level(sync_with_ratio(0.509), 0.02), 0.5);
    EXPECT_EQ(dancer_tempo_level(sync_with_ratio(1.015), 0.02), 1.0);
    EXPECT_EQ(dancer_tempo_level(sync_with_ratio(1.97), 0.02), 2.0);
    EXPECT_FALSE(dancer_tempo_level(sync_with_ratio(0.53), 0.02)) << "6% off half: another tempo";
    EXPECT_FALSE(dancer_tempo_level(sync_with_ratio(1.5), 0.02)) << "3:2 is not a level the dancer can keep";
    EXPECT_FALSE(dancer_tempo_level(sync_with_ratio(0.0), 0.02)) << "no beat in the motion";
}

TEST(FollowDancerEightCounts, MovesTheHeardEightCountsOntoTheDancersOne) {
    // Heard: 8-counts from the first beat (1.0 s). The dancer, from offset 0.25 s, counts
    // "one" at mocap 1.75 s = audio 2.0 s: heard beat 2, so the 8-counts move 2 beats later.
    auto heard = grid_120(1.0, 64, 4, 0);
    const auto dancer = grid_120(1.75, 40, 4, 0);
    const auto moved = follow_dancer_eight_counts(heard, dancer, 0.25, kTolerance);
    ASSERT_TRUE(moved);
    EXPECT_EQ(*moved, 2);
    ASSERT_FALSE(heard.eight_count_indices.empty());
    EXPECT_EQ(heard.eight_count_indices.front() % 8, 2u);
    EXPECT_EQ(heard.downbeat_indices.front() % 4, 2u);
    EXPECT_EQ(heard.beats.size(), 64u) << "the beats stay";
    heard.validate();
}

TEST(FollowDancerEightCounts, ReportsTheShortWayRoundAndZeroWhenTheyAgree) {
    auto heard = grid_120(1.0, 64, 4, 0);
    // One at audio 4.0 s = heard beat 6: six beats later is two beats earlier in an 8-count.
    EXPECT_EQ(follow_dancer_eight_counts(heard, grid_120(3.75, 40, 4, 0), 0.25, kTolerance), -2);
    auto again = grid_120(1.0, 64, 4, 0);
    EXPECT_EQ(follow_dancer_eight_counts(again, grid_120(4.75, 40, 4, 0), 0.25, kTolerance), 0) << "beat 8: already a one";
    EXPECT_EQ(again.eight_count_indices.front() % 8, 0u);
}

TEST(FollowDancerEightCounts, ABeatTheTrackerAddedShiftsOneBarNotEveryBarAfterIt) {
    // Heard: 120 BPM from 1.0 s with one extra beat at 16.25 s, counted from the first beat.
    auto heard = grid_120(1.0, 64, 4, 0);
    heard.beats.insert(heard.beats.begin() + 31, 16.25);
    audio::assign_downbeats(heard, 0);
    audio::assign_eight_counts(heard, 0);
    const auto dancer = grid_120(1.0, 64, 4, 0);  // offset 0: the dancer's ones at 1 + 4k s
    ASSERT_TRUE(follow_dancer_eight_counts(heard, dancer, 0.0, kTolerance));
    heard.validate();
    const auto ones = heard.eight_count_times();
    for (double t : dancer.eight_count_times()) {
        if (t > heard.beats.back()) break;
        bool found = false;
        for (double o : ones) found = found || std::abs(o - t) < 1e-9;
        EXPECT_TRUE(found) << "no heard 8-count at the dancer's one " << t;
    }
    for (double o : ones) EXPECT_NE(o, 16.25);
}

TEST(FollowDancerEightCounts, LeavesTheGridAloneWhenTheCountsCannotBeCompared) {
    const auto original = grid_120(1.0, 64, 4, 0);
    auto heard = original;
    EXPECT_FALSE(follow_dancer_eight_counts(heard, grid_120(1.75, 40, 3, 0), 0.25, kTolerance)) << "3/4 dancer, 4/4 music";
    auto dancer_without = grid_120(1.75, 40, 4, 0);
    dancer_without.eight_count_indices.clear();
    EXPECT_FALSE(follow_dancer_eight_counts(heard, dancer_without, 0.25, kTolerance));
    EXPECT_FALSE(follow_dancer_eight_counts(heard, grid_120(1.75, 40, 4, 0), 60.0, kTolerance)) << "after the music ends";
    EXPECT_FALSE(follow_dancer_eight_counts(heard, grid_120(1.75, 40, 4, 0), 0.5, kTolerance))
        << "at this offset the dancer's one falls between two heard beats";
    EXPECT_EQ(heard.eight_count_indices, original.eight_count_indices);
    EXPECT_EQ(heard.downbeat_indices, original.downbeat_indices);
}

}  // namespace
}  // namespace choreoseg::pipeline

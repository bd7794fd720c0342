// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/refiner.h"

#include <gtest/gtest.h>

#include "fusion_fixtures.h"

using namespace choreoseg;
using fusion::BoundarySource;
using fusion::Candidate;

TEST(SnapBeat, PullsInWithinAQuarterBeatAndNotBeyond) {
    const auto grid = test::grid_120();  // 0.5 s beats
    EXPECT_EQ(fusion::snap_beat(grid, 4.0 + 0.12, 0.25), std::optional<std::size_t>(8));
    EXPECT_EQ(fusion::snap_beat(grid, 4.0 - 0.125, 0.25),
              std::optional<std::size_t>(8));  // on the edge
    EXPECT_FALSE(fusion::snap_beat(grid, 4.0 + 0.13, 0.25));
    EXPECT_FALSE(fusion::snap_beat(grid, 4.25, 0.25));  // the off-beat
    EXPECT_EQ(fusion::snap_beat(grid, 4.25, 0.5),
              std::optional<std::size_t>(8));  // ties go to the earlier
}

TEST(SnapBeat, EmptyGridSnapsNothing) {
    audio::BeatGrid grid;
    EXPECT_FALSE(fusion::snap_beat(grid, 1.0, 0.25));
}

TEST(SnapCandidates, SymmetryWithoutBeatIsDroppedFootstepStays) {
    const auto grid = test::grid_120();
    const std::vector<double> t{2.05, 3.25, 6.9};
    const auto sym =
        fusion::snap_candidates(grid, t, BoundarySource::Symmetry, 0.25, fusion::Unsnapped::Drop);
    ASSERT_EQ(sym.size(), 2u);
    EXPECT_EQ(*sym[0].beat, 4u);
    EXPECT_DOUBLE_EQ(sym[0].audio_time_s, 2.0);
    EXPECT_EQ(*sym[1].beat, 14u);
    const auto steps =
        fusion::snap_candidates(grid, t, BoundarySource::Footstep, 0.25, fusion::Unsnapped::Keep);
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_FALSE(steps[1].beat);
    EXPECT_DOUBLE_EQ(steps[1].audio_time_s, 3.25);
}

TEST(EqualIntervalStretches, FindsRunsOfEqualIntervals) {
    const auto grid = test::grid_120();
    // Steps every beat from 0 to 4 s, then every two beats to 8 s, then irregular.
    std::vector<double> t;
    for (double x = 0.0; x <= 4.0; x += 0.5) t.push_back(x);
    for (double x = 5.0; x <= 8.0; x += 1.0) t.push_back(x);
    t.push_back(8.5);
    t.push_back(10.0);
    const auto s = fusion::equal_interval_stretches(grid, t, 0.25, 2);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_DOUBLE_EQ(s[0].start_s, 0.0);
    EXPECT_DOUBLE_EQ(s[0].end_s, 4.0);
    EXPECT_EQ(s[0].intervals, 8u);
    EXPECT_DOUBLE_EQ(s[1].start_s, 4.0);
    EXPECT_DOUBLE_EQ(s[1].end_s, 8.0);
}

TEST(EqualIntervalStretches, FirstStepLiftsOneIntervalEarlyUnlessItEndsTheStretchBefore) {
    const auto grid = test::grid_120();
    // Landings every two beats (1 s) from 3 s to 5 s, then every beat from 5 s to 7 s.
    const std::vector<double> t{3.0, 4.0, 5.0, 5.5, 6.0, 6.5, 7.0};
    const auto s = fusion::equal_interval_stretches(grid, t, 0.25, 2, true);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_TRUE(s[0].starts_with_lift);
    EXPECT_DOUBLE_EQ(s[0].start_s, 2.0);  // the step landing at 3 s began at 2 s
    EXPECT_DOUBLE_EQ(s[0].first_landing_s, 3.0);
    EXPECT_FALSE(s[1].starts_with_lift);  // 5 s ends the first stretch: the second starts on it
    EXPECT_DOUBLE_EQ(s[1].start_s, 5.0);
    EXPECT_DOUBLE_EQ(s[1].end_s, 7.0);
    EXPECT_DOUBLE_EQ(fusion::equal_interval_stretches(grid, t, 0.25, 2, false)[0].start_s, 3.0);
}

TEST(EqualIntervalStretches, ToleranceIsInBeats) {
    const auto grid = test::grid_120();
    const std::vector<double> t{0.0, 0.5, 1.1, 1.6};  // intervals 0.5, 0.6, 0.5: 0.2 beat apart
    EXPECT_EQ(fusion::equal_interval_stretches(grid, t, 0.25, 2).size(), 1u);
    EXPECT_TRUE(fusion::equal_interval_stretches(grid, t, 0.1, 2).empty());
    // Two intervals are the least the rule can compare.
    EXPECT_TRUE(fusion::equal_interval_stretches(grid, {0.0, 0.5}, 0.25, 2).empty());
}

TEST(RemoveInsideStretches, KeepsEightCountsAndTheStretchEnds) {
    std::vector<Candidate> c{{1.0, 2, {BoundarySource::Footstep}},
                             {2.0, 4, {BoundarySource::Symmetry}},
                             {4.0, 8, {BoundarySource::EightCount}},
                             {5.0, 10, {BoundarySource::Footstep}},
                             {7.0, 14, {BoundarySource::Symmetry}}};
    fusion::remove_inside_stretches(c, {{1.0, 5.0, 8}});
    ASSERT_EQ(c.size(), 4u);
    EXPECT_DOUBLE_EQ(c[0].audio_time_s, 1.0);
    EXPECT_DOUBLE_EQ(c[1].audio_time_s, 4.0);
    EXPECT_DOUBLE_EQ(c[2].audio_time_s, 5.0);
    EXPECT_DOUBLE_EQ(c[3].audio_time_s, 7.0);
}

TEST(MergeCandidates, SameBeatJoinsSources) {
    auto m = fusion::merge_candidates({{4.0, 8, {BoundarySource::Footstep}},
                                       {2.0, 4, {BoundarySource::Symmetry}},
                                       {4.0, 8, {BoundarySource::EightCount}},
                                       {4.2, std::nullopt, {BoundarySource::Footstep}}});
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(*m[1].beat, 8u);
    EXPECT_EQ(m[1].sources.size(), 2u);
    EXPECT_FALSE(m[2].beat);
}

TEST(EnforceMinSegment, KeepsTheBetterSupportedOfTwoBoundariesOneBeatApart) {
    const auto grid = test::grid_120();
    std::vector<Candidate> c{
        {4.0, 8, {BoundarySource::EightCount}},
        {4.5, 9, {BoundarySource::Symmetry}},  // one beat after an 8-count: goes
        {6.5, 13, {BoundarySource::Symmetry}},
        {7.0,
         14,
         {BoundarySource::Symmetry, BoundarySource::Footstep}},  // two cues beat one: stays
        {10.0, 20, {BoundarySource::Symmetry}},                  // a tie: the earlier stays
        {10.5, 21, {BoundarySource::Symmetry}},
        {11.5, 23, {BoundarySource::Footstep}},  // two beats after 21: both stay
    };
    fusion::enforce_min_segment(c, grid, 2.0);
    std::vector<std::size_t> beats;
    for (const auto& x : c) beats.push_back(*x.beat);
    EXPECT_EQ(beats, (std::vector<std::size_t>{8, 14, 20, 23}));
}

TEST(EnforceMinSegment, UnsnappedFootstepIsMeasuredAlongTheGrid) {
    const auto grid = test::grid_120();
    std::vector<Candidate> c{{4.0, 8, {BoundarySource::EightCount}},
                             {4.9, std::nullopt, {BoundarySource::Footstep}}};
    fusion::enforce_min_segment(c, grid, 2.0);  // 1.8 beats apart
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(*c[0].beat, 8u);
    std::vector<Candidate> d{{4.0, 8, {BoundarySource::EightCount}},
                             {5.1, std::nullopt, {BoundarySource::Footstep}}};
    fusion::enforce_min_segment(d, grid, 2.0);  // 2.2 beats apart
    EXPECT_EQ(d.size(), 2u);
}

TEST(EnforceMinSegment, ZeroTurnsItOff) {
    const auto grid = test::grid_120();
    std::vector<Candidate> c{{4.0, 8, {BoundarySource::EightCount}},
                             {4.5, 9, {BoundarySource::Symmetry}}};
    fusion::enforce_min_segment(c, grid, 0.0);
    EXPECT_EQ(c.size(), 2u);
}

TEST(MergeIntoEightCounts, AbsorbsNearbyCuesOnly) {
    const auto grid = test::grid_120();
    std::vector<Candidate> c{{3.5, 7, {BoundarySource::Symmetry}},
                             {4.0, 8, {BoundarySource::EightCount}},
                             {5.0, 10, {BoundarySource::Footstep}}};
    fusion::merge_into_eight_counts(c, grid, 1.0);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].sources.size(), 2u);
    EXPECT_EQ(*c[1].beat, 10u);
}

TEST(ToBoundaries, AppliesTheOffsetAndDropsWhatLiesOutsideTheTake) {
    fusion::Timeline tl{100.0, 501, 2.0};  // mocap 0..5 s = audio 2..7 s
    const auto b = fusion::to_boundaries({{1.5, 3, {BoundarySource::EightCount}},
                                          {2.0, 4, {BoundarySource::EightCount}},
                                          {4.505, 9, {BoundarySource::Symmetry}},
                                          {7.0, 14, {BoundarySource::Footstep}},
                                          {7.5, 15, {BoundarySource::Footstep}}},
                                         tl);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(b[0].frame, 0u);
    EXPECT_NEAR(b[1].time_s, 2.505, 1e-12);
    EXPECT_NEAR(b[1].audio_time_s, 4.505, 1e-12);
    EXPECT_EQ(b[1].frame, 251u);  // 250.5 rounds away from zero
    EXPECT_EQ(b[2].frame, 500u);
}

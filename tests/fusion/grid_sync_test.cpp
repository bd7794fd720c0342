// SPDX-License-Identifier: GPL-3.0-or-later
// The dancer's grid against the heard one: the offset from beats against beats, and whether the
// dancer follows the music.
#include <gtest/gtest.h>

#include <cmath>

#include "choreoseg/fusion/grid_sync.h"
#include "choreoseg/fusion/offset_estimation.h"

using namespace choreoseg;

namespace {

// Beats at `bpm` from first_s to end_s, downbeats every 4, 8-counts every 8 from the first.
audio::BeatGrid steady(double bpm, double first_s, double end_s) {
    audio::ManualGridSpec spec;
    spec.bpm = bpm;
    spec.first_beat_s = first_s;
    spec.end_s = end_s;
    auto g = audio::make_manual_grid(spec);
    g.tempo = audio::Tempo{bpm, 1.0};
    return g;
}

// Heard beats whose tempo swings +-amp around bpm (a live band, or the drift of a heard grid).
audio::BeatGrid wandering(double bpm, double amp, double first_s, double end_s) {
    audio::BeatGrid g;
    g.tempo = audio::Tempo{bpm, 1.0};
    double t = first_s;
    for (std::size_t i = 0; t <= end_s; ++i) {
        g.beats.push_back(t);
        if (i % 4 == 0) g.downbeat_indices.push_back(i);
        if (i % 8 == 0) g.eight_count_indices.push_back(i);
        t += 60.0 / (bpm * (1.0 + amp * std::sin(2.0 * M_PI * t / 40.0)));
    }
    return g;
}

fusion::OffsetSearch around(double centre_s, double range_s = 10.0) {
    fusion::OffsetSearch s;
    s.center_s = centre_s;
    s.range_s = range_s;
    return s;
}

}  // namespace

// The take starts 2.37 s into the music and dances from its own count one; the 8-counts pick
// the right whole beat out of the many that line the beats up equally well.
TEST(OffsetFromGrids, BeatsAndEightCountsFindTheOffset) {
    const auto heard = steady(120.0, 0.5, 60.0);
    // The dancer's beats, mocap time: the music's beats from its 9th (an 8-count start) on.
    const double offset = 0.5 + 8 * 0.5 - 2.13;  // audio time of mocap frame 0
    auto motion = steady(120.0, 2.13, 40.0);
    // 8-counts repeat every 4 s; within +-1.5 s of 2 s only one lines up.
    const auto e = fusion::estimate_offset_from_grids(heard, motion, around(2.0, 1.5));
    EXPECT_NEAR(e.offset_s, offset, 0.005);
    EXPECT_GT(e.confidence, 0.9);
    EXPECT_GE(std::fabs(e.runner_up_offset_s - e.offset_s), 0.25 - 1e-9);
    EXPECT_GT(e.whole_beat_margin, 0.2);
}

// The same take with its first beat 1.2 ms off the 5 ms scan: the offset is found between the
// steps, not rounded to one.
TEST(OffsetFromGrids, OffsetBetweenScanStepsIsFoundBetweenThem) {
    const auto heard = steady(120.0, 0.5, 60.0);
    const double offset = 0.5 + 8 * 0.5 - 2.1312;  // 2.3688 s: 1.2 ms from the nearest step
    const auto motion = steady(120.0, 2.1312, 40.0);
    const auto e = fusion::estimate_offset_from_grids(heard, motion, around(2.0, 1.5));
    EXPECT_NEAR(e.offset_s, offset, 0.0003);
}

TEST(OffsetFromGrids, WithoutEightCountsWholeBeatsAreATie) {
    auto heard = steady(120.0, 0.5, 60.0);
    auto motion = steady(120.0, 2.13, 40.0);
    heard.eight_count_indices.clear();
    const auto e = fusion::estimate_offset_from_grids(heard, motion, around(0.0, 10.0));
    EXPECT_LT(e.whole_beat_margin, 0.05);
    // The beat phase is still right: some whole number of beats from the truth.
    const double beats = (e.offset_s - (4.5 - 2.13)) / 0.5;
    EXPECT_NEAR(beats, std::round(beats), 0.01);
}

TEST(OffsetFromGrids, RejectsEmptyGrids) {
    const auto heard = steady(120.0, 0.5, 10.0);
    EXPECT_THROW(fusion::estimate_offset_from_grids(heard, audio::BeatGrid{}), std::invalid_argument);
    EXPECT_THROW(fusion::estimate_offset_from_grids(audio::BeatGrid{}, heard), std::invalid_argument);
}

TEST(GridSync, ADancerOnTheMusicFollowsIt) {
    const auto heard = steady(126.0, 0.3, 90.0);
    const auto motion = steady(126.0, 0.3 + 16 * 60.0 / 126.0 - 6.0, 70.0);  // frame 0 at 6.0 s
    const auto s = fusion::compare_grids(heard, motion, around(6.0, 5.0));
    EXPECT_TRUE(s.follows_audio) << s.reason;
    EXPECT_NEAR(s.ratio, 1.0, 1e-9);
    EXPECT_NEAR(s.offset_s, 6.0, 0.005);
    EXPECT_GT(s.on_beat_fraction, 0.99);
    EXPECT_LT(s.drift_beats, 0.01);
    EXPECT_TRUE(s.reason.empty());
}

TEST(GridSync, HalfTimeStillFollows) {
    const auto heard = steady(140.0, 0.0, 80.0);
    const auto motion = steady(70.0, 0.0, 60.0);
    const auto s = fusion::compare_grids(heard, motion, around(0.0, 2.0));
    EXPECT_NEAR(s.ratio, 0.5, 1e-9);
    EXPECT_TRUE(s.follows_audio) << s.reason;
}

// A take resampled to 120 BPM against a 126 BPM song: the tempi differ.
TEST(GridSync, ADifferentTempoDoesNotFollow) {
    const auto heard = steady(126.3, 0.0, 90.0);
    const auto motion = steady(120.0, 0.0, 80.0);
    const auto s = fusion::compare_grids(heard, motion, around(6.0, 10.0));
    EXPECT_FALSE(s.follows_audio);
    EXPECT_NEAR(s.ratio, 120.0 / 126.3, 1e-9);
    EXPECT_NE(s.reason.find("different tempo"), std::string::npos) << s.reason;
}

// The same mean tempo, but the music breathes and the motion does not: they drift apart.
TEST(GridSync, DriftDoesNotFollow) {
    const auto heard = wandering(120.0, 0.03, 0.0, 90.0);
    const auto motion = steady(120.0, 0.0, 80.0);
    const auto s = fusion::compare_grids(heard, motion, around(0.0, 10.0));
    EXPECT_NEAR(s.ratio, 1.0, 1e-9);
    EXPECT_FALSE(s.follows_audio);
    EXPECT_GT(s.drift_beats, 0.3);
    EXPECT_LT(s.on_beat_fraction, 0.8);
}

TEST(GridSync, NoMotionBeatNeverFollows) {
    const auto heard = steady(120.0, 0.0, 30.0);
    const auto s = fusion::compare_grids(heard, audio::BeatGrid{}, around(0.0));
    EXPECT_FALSE(s.follows_audio);
    EXPECT_EQ(s.reason, "no beat in the motion");
    EXPECT_EQ(s.motion_bpm, 0.0);
}

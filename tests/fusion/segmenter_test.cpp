// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/segmenter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "fusion_fixtures.h"

using namespace choreoseg;
using fusion::BoundarySource;
using fusion::Method;
using test::frame_at_beat;

namespace {
constexpr std::size_t kNoBeat = static_cast<std::size_t>(-1);

// 32 beats at 120 bpm, mocap at 100 fps covering beats 0..32 (16 s), no offset.
struct Dance {
    audio::BeatGrid grid = test::grid_120(40);
    motion::MotionCandidates mc = test::empty_candidates(1601);
    fusion::Timeline tl{100.0, 1601, 0.0};
};

// okada with the hand-set rules instead of the learned decision: what these tests pin down.
fusion::SegmentParams rules() {
    fusion::SegmentParams p;
    p.learned_decision = false;
    return p;
}

void add_steps(motion::MotionCandidates& mc, double from_beat, double to_beat, double every_beats) {
    for (double b = from_beat; b <= to_beat + 1e-9; b += every_beats)
        mc.footsteps.push_back(
            {frame_at_beat(b), mc.footsteps.size() % 2 ? motion::Side::Right : motion::Side::Left});
}
}  // namespace

TEST(Segment, Beats8CutsOnEveryEightCountInsideTheTake) {
    Dance d;
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Beats8);
    EXPECT_EQ(test::beat_indices(s.boundaries), (std::vector<std::size_t>{0, 8, 16, 24, 32}));
    for (const auto& b : s.boundaries) EXPECT_TRUE(test::has(b, BoundarySource::EightCount));
    // Frame 0 starts the first segment; the 8-count on the very last frame starts none.
    ASSERT_EQ(s.segments.size(), 4u);
    EXPECT_EQ(s.segments[0].start_frame, 0u);
    EXPECT_EQ(s.segments[0].end_frame, 399u);
    EXPECT_DOUBLE_EQ(s.segments[0].beats, 8.0);
    EXPECT_EQ(s.segments[1].start_frame, 400u);
    EXPECT_EQ(s.segments[3].start_frame, 1200u);
    EXPECT_EQ(s.segments[3].end_frame, 1600u);
    EXPECT_DOUBLE_EQ(s.segments[3].beats, 8.0);
}

TEST(Segment, Beats4IsInPhaseWithTheEightCounts) {
    Dance d;
    d.grid = test::grid_120(40, 0.0);
    audio::assign_eight_counts(d.grid, 1);  // 8-counts start at beat 4
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Beats4);
    EXPECT_EQ(test::beat_indices(s.boundaries),
              (std::vector<std::size_t>{0, 4, 8, 12, 16, 20, 24, 28, 32}));
    EXPECT_TRUE(test::has(s.boundaries[1], BoundarySource::EightCount));
    EXPECT_FALSE(test::has(s.boundaries[2], BoundarySource::EightCount));
}

TEST(Segment, OkadaSnapsSymmetryDropsStraysAndKeepsUnsnappedFootsteps) {
    Dance d;
    d.mc.symmetry.push_back({frame_at_beat(4.2), true, 3.0});     // snaps to beat 4
    d.mc.symmetry.push_back({frame_at_beat(13.5), false, 40.0});  // off-beat: a false detection
    d.mc.footsteps.push_back(
        {frame_at_beat(20.5), motion::Side::Left});  // off-beat: stays where it is
    d.mc.footsteps.push_back({frame_at_beat(27.1), motion::Side::Right});  // snaps to 27
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper);
    EXPECT_EQ(test::beat_indices(s.boundaries),
              (std::vector<std::size_t>{0, 4, 8, 16, kNoBeat, 24, 27, 32}));
    EXPECT_TRUE(test::has(s.boundaries[1], BoundarySource::Symmetry));
    EXPECT_NEAR(s.boundaries[4].time_s, 10.25, 1e-9);
    EXPECT_TRUE(test::has(s.boundaries[4], BoundarySource::Footstep));
    EXPECT_EQ(s.boundaries[6].frame, frame_at_beat(27.0));
}

TEST(Segment, FootstepIntervalRuleRemovesCandidatesInsideAnEvenStretch) {
    Dance d;
    add_steps(d.mc, 8.0, 20.0, 1.0);   // one step a beat over beats 8..20: one primitive
    add_steps(d.mc, 22.0, 30.0, 2.0);  // then one every two beats
    d.mc.symmetry.push_back({frame_at_beat(12.0), true, 2.0});  // inside the first stretch: removed
    d.mc.symmetry.push_back({frame_at_beat(4.0), true, 2.0});   // outside any stretch: stays
    fusion::SegmentParams p = rules();
    p.footstep_stretch_includes_first_step = false;  // the stretch starts at its first landing
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper, p);
    // 8, 16, 24 are 8-counts (kept); 20 is where the step rhythm changes (the first stretch
    // ends and the two-beat stretch 20..30 begins, so 22 is inside it); 30 ends the second.
    EXPECT_EQ(test::beat_indices(s.boundaries),
              (std::vector<std::size_t>{0, 4, 8, 16, 20, 24, 30, 32}));
    EXPECT_TRUE(test::has(s.boundaries[2], BoundarySource::Footstep));  // 8: step and 8-count
    EXPECT_TRUE(test::has(s.boundaries[2], BoundarySource::EightCount));
}

TEST(Segment, AStretchStartsWhereItsFirstStepLifted) {
    Dance d;
    add_steps(d.mc, 13.0, 20.0, 1.0);  // landings 13..20: the first step lifted on beat 12
    d.mc.symmetry.push_back({frame_at_beat(14.0), true, 2.0});  // inside: removed
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper);
    EXPECT_EQ(test::beat_indices(s.boundaries),
              (std::vector<std::size_t>{0, 8, 12, 16, 20, 24, 32}));
    EXPECT_TRUE(test::has(s.boundaries[2], BoundarySource::Footstep));
}

TEST(Segment, OkadaDropsOneCountSegmentsThatThePaperKeeps) {
    Dance d;
    d.mc.symmetry.push_back({frame_at_beat(9.0), true, 2.0});   // one beat after an 8-count
    d.mc.symmetry.push_back({frame_at_beat(12.0), true, 2.0});  // legit
    const auto paper = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper);
    EXPECT_EQ(test::beat_indices(paper.boundaries),
              (std::vector<std::size_t>{0, 8, 9, 12, 16, 24, 32}));
    const auto ours = fusion::segment(d.grid, d.mc, d.tl, Method::Okada, rules());
    EXPECT_EQ(test::beat_indices(ours.boundaries),
              (std::vector<std::size_t>{0, 8, 12, 16, 24, 32}));
    fusion::SegmentParams p = rules();
    p.min_segment_beats = 0.0;
    p.downbeat_window_beats = 0.0;
    EXPECT_EQ(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, p).boundaries.size(), 7u);
}

TEST(Segment, OkadaMovesCuesWithinABeatOfADownbeatOntoIt) {
    Dance d;
    d.mc.footsteps.push_back(
        {frame_at_beat(20.5), motion::Side::Left});  // half a beat after a bar line
    d.mc.footsteps.push_back(
        {frame_at_beat(27.1), motion::Side::Right});            // snaps to 27, a beat before 28
    d.mc.symmetry.push_back({frame_at_beat(10.0), true, 2.0});  // mid-bar: stays
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Okada, rules());
    EXPECT_EQ(test::beat_indices(s.boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, 20, 24, 28, 32}));
    EXPECT_TRUE(test::has(s.boundaries[4], BoundarySource::Footstep));
    // The paper's rules leave them where the beats put them.
    const auto paper = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper);
    EXPECT_EQ(test::beat_indices(paper.boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, kNoBeat, 24, 27, 32}));
}

TEST(Segment, SymmetryAndShiratoriBaselinesUseOnlyTheirCue) {
    Dance d;
    d.mc.symmetry.push_back({frame_at_beat(5.1), true, 2.0});
    d.mc.motion_beats.push_back({frame_at_beat(6.9), 0.1});
    d.mc.motion_beats.push_back({frame_at_beat(9.5), 0.1});  // off-beat: dropped
    const auto sym = fusion::segment(d.grid, d.mc, d.tl, Method::Symmetry);
    EXPECT_EQ(test::beat_indices(sym.boundaries), (std::vector<std::size_t>{5}));
    const auto shi = fusion::segment(d.grid, d.mc, d.tl, Method::Shiratori);
    EXPECT_EQ(test::beat_indices(shi.boundaries), (std::vector<std::size_t>{7}));
    EXPECT_TRUE(test::has(shi.boundaries[0], BoundarySource::MotionBeat));
}

TEST(Segment, FootstepsBaselineAppliesTheIntervalRule) {
    Dance d;
    add_steps(d.mc, 2.0, 10.0, 1.0);  // landings 2..10: one primitive from the lift at 1 to 10
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Footsteps);
    EXPECT_EQ(test::beat_indices(s.boundaries), (std::vector<std::size_t>{1, 10}));
}

TEST(Segment, OffsetMovesTheGridOverTheTake) {
    Dance d;
    d.grid = test::grid_120(60, 0.0);
    d.tl.offset_s = 1.0;  // mocap frame 0 is audio 1 s = beat 2
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Beats8);
    EXPECT_EQ(test::beat_indices(s.boundaries), (std::vector<std::size_t>{8, 16, 24, 32}));
    EXPECT_DOUBLE_EQ(s.boundaries[0].audio_time_s, 4.0);
    EXPECT_DOUBLE_EQ(s.boundaries[0].time_s, 3.0);
    EXPECT_EQ(s.boundaries[0].frame, 300u);
    EXPECT_EQ(s.segments.front().start_frame, 0u);
    EXPECT_EQ(s.segments.front().end_frame, 299u);
    EXPECT_DOUBLE_EQ(s.segments.front().beats, 6.0);
    EXPECT_FALSE(s.segments.front().start_beat);
}

TEST(Segment, SegmentsTileTheTake) {
    Dance d;
    d.mc.footsteps.push_back({frame_at_beat(3.4), motion::Side::Left});
    const auto s = fusion::segment(d.grid, d.mc, d.tl, Method::Okada, rules());
    ASSERT_FALSE(s.segments.empty());
    EXPECT_EQ(s.segments.front().start_frame, 0u);
    EXPECT_EQ(s.segments.back().end_frame, 1600u);
    for (std::size_t i = 1; i < s.segments.size(); ++i)
        EXPECT_EQ(s.segments[i].start_frame, s.segments[i - 1].end_frame + 1);
}

TEST(Segment, RejectsAnInvalidGridOrAnEmptyTake) {
    Dance d;
    d.grid.eight_count_indices.push_back(1);  // not a downbeat
    EXPECT_THROW(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, rules()), std::invalid_argument);
    Dance e;
    e.tl.frame_count = 0;
    EXPECT_THROW(fusion::segment(e.grid, e.mc, e.tl, Method::Okada, rules()), std::invalid_argument);
}

TEST(Method, NamesRoundTrip) {
    for (Method m : fusion::all_methods())
        EXPECT_EQ(fusion::parse_method(fusion::method_name(m)), m);
    EXPECT_FALSE(fusion::parse_method("okada2"));
    EXPECT_EQ(fusion::all_methods().size(), 7u);
}

TEST(Segment, OkadaDropsFootstepsThatFoundNoBeatSoSegmentsAreWholeBeats) {
    Dance d;
    d.mc.footsteps.push_back({frame_at_beat(10.5), motion::Side::Left});  // off-beat, mid-bar
    const auto ours = fusion::segment(d.grid, d.mc, d.tl, Method::Okada, rules());
    EXPECT_EQ(test::beat_indices(ours.boundaries), (std::vector<std::size_t>{0, 8, 16, 24, 32}));
    for (const auto& s : ours.segments) EXPECT_DOUBLE_EQ(s.beats, std::round(s.beats));
    const auto paper = fusion::segment(d.grid, d.mc, d.tl, Method::OkadaPaper);
    EXPECT_EQ(test::beat_indices(paper.boundaries),
              (std::vector<std::size_t>{0, 8, kNoBeat, 16, 24, 32}));
    fusion::SegmentParams keep = rules();
    keep.drop_unsnapped_footsteps = false;
    EXPECT_EQ(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, keep).boundaries.size(), 6u);
}

TEST(Segment, MinCuesTwoKeepsOnlyBoundariesWhereCuesAgree) {
    Dance d;
    d.mc.symmetry.push_back({frame_at_beat(10.0), true, 2.0});
    d.mc.footsteps.push_back({frame_at_beat(10.0), motion::Side::Left});  // agrees with symmetry
    d.mc.symmetry.push_back({frame_at_beat(26.0), true, 2.0});            // alone
    fusion::SegmentParams p = rules();
    EXPECT_EQ(test::beat_indices(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, p).boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, 24, 26, 32}));
    p.min_cues = 2;
    EXPECT_EQ(test::beat_indices(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, p).boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, 24, 32}));
}

TEST(Segment, OffBarMinCuesTwoDropsLoneCuesOffTheBarLinesOnly) {
    Dance d;
    d.mc.symmetry.push_back({frame_at_beat(10.0), true, 2.0});
    d.mc.footsteps.push_back({frame_at_beat(10.0), motion::Side::Left});  // off the bar, agreeing
    d.mc.symmetry.push_back({frame_at_beat(20.0), true, 2.0});            // on a bar line, alone
    d.mc.symmetry.push_back({frame_at_beat(26.0), true, 2.0});            // off the bar, alone
    fusion::SegmentParams p = rules();
    EXPECT_EQ(test::beat_indices(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, p).boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, 20, 24, 26, 32}));
    p.off_bar_min_cues = 2;
    EXPECT_EQ(test::beat_indices(fusion::segment(d.grid, d.mc, d.tl, Method::Okada, p).boundaries),
              (std::vector<std::size_t>{0, 8, 10, 16, 20, 24, 32}));
}

namespace {
// A method that exists only here: a boundary on every third beat, and what it was handed.
fusion::SegmentParams g_params_seen;
std::vector<fusion::Candidate> every_third_beat(const fusion::MethodInput& in, fusion::Segmentation&) {
    g_params_seen = in.params;
    std::vector<fusion::Candidate> out;
    for (std::size_t i = 0; i < in.grid.beats.size(); i += 3)
        out.push_back({in.grid.beats[i], i, {BoundarySource::FourBeats}});
    return out;
}
}  // namespace

// A method is its run function plus its table entry: segment() runs whatever entry it is given,
// on the paper's values when the entry says so.
TEST(Segment, RunsTheMethodItsTableEntryNames) {
    Dance d;
    const fusion::MethodInfo third{Method::Beats4, "every-third-beat", every_third_beat, false, false, false, false};
    fusion::SegmentParams p;
    p.merge_window_beats = 3.0;
    const auto s = fusion::segment(d.grid, d.mc, d.tl, third, p);
    ASSERT_FALSE(s.boundaries.empty());
    for (const auto& b : s.boundaries) {
        ASSERT_TRUE(b.beat);
        EXPECT_EQ(*b.beat % 3, 0u) << *b.beat;
    }
    EXPECT_DOUBLE_EQ(g_params_seen.merge_window_beats, 3.0);
    auto paper = third;
    paper.paper_values = true;
    fusion::segment(d.grid, d.mc, d.tl, paper, p);
    EXPECT_DOUBLE_EQ(g_params_seen.merge_window_beats, 0.0) << "the paper merges nothing";
    EXPECT_FALSE(g_params_seen.learned_decision) << "the paper decides by its rules";
}

TEST(Method, EveryEntryOfTheTableRunsAndIsNamedOnce) {
    Dance d;
    std::set<std::string> names;
    for (const auto& m : fusion::method_table()) {
        EXPECT_TRUE(names.insert(m.name).second) << m.name;
        ASSERT_NE(m.run, nullptr) << m.name;
        EXPECT_EQ(&fusion::method_info(m.method), &m) << m.name;
        EXPECT_NO_THROW(fusion::segment(d.grid, d.mc, d.tl, m.method)) << m.name;
    }
    EXPECT_EQ(fusion::all_methods().size(), fusion::method_table().size());
}

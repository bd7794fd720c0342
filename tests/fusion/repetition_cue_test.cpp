// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/repetition_cue.h"

#include <gtest/gtest.h>

#include "choreoseg/fusion/segmenter.h"
#include "fusion_fixtures.h"
#include "support/figure_sequence.h"

using namespace choreoseg;
using fusion::BoundarySource;
using fusion::Candidate;
using fusion::has_source;

namespace {
Candidate at_beat(const audio::BeatGrid& g, std::size_t beat, BoundarySource s) {
    return {g.beats[beat], beat, {s}};
}
}  // namespace

// 8-counts on beats 0, 8, 16...; bar lines every 4 beats. The change is high on beats 6 (off
// the bar lines), 12 (a bar line) and 16 (an 8-count).
TEST(RepetitionCue, MakesBarLinesBoundariesAndGatesTheOtherCues) {
    const auto g = test::grid_120(40);
    std::vector<double> change(g.beats.size(), 0.1);
    change[6] = change[12] = change[16] = 0.9;
    std::vector<Candidate> c = {at_beat(g, 6, BoundarySource::Footstep), at_beat(g, 8, BoundarySource::EightCount),
                                at_beat(g, 10, BoundarySource::Symmetry), at_beat(g, 16, BoundarySource::EightCount)};
    auto gated = c;
    fusion::apply_repetition_cue(gated, g, change, 0.35, true);
    ASSERT_EQ(test::beat_indices(gated), (std::vector<std::size_t>{6, 8, 12, 16}));
    EXPECT_TRUE(has_source(gated[0], BoundarySource::Footstep));  // supported: stays, off the bar lines too
    EXPECT_TRUE(has_source(gated[2], BoundarySource::Repetition));
    EXPECT_EQ(gated[2].sources.size(), 1u);
    // An 8-count is a boundary anyway and is not also a repetition boundary.
    EXPECT_FALSE(has_source(gated[3], BoundarySource::Repetition));

    auto open = c;
    fusion::apply_repetition_cue(open, g, change, 0.35, false);
    EXPECT_EQ(test::beat_indices(open), (std::vector<std::size_t>{6, 8, 10, 12, 16}));
}

TEST(RepetitionCue, ACandidateOnARepetitionBarLineGainsTheSource) {
    const auto g = test::grid_120(40);
    std::vector<double> change(g.beats.size(), 0.0);
    change[20] = 0.5;
    std::vector<Candidate> c = {at_beat(g, 20, BoundarySource::Footstep)};
    fusion::apply_repetition_cue(c, g, change, 0.35, true);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_TRUE(has_source(c[0], BoundarySource::Footstep));
    EXPECT_TRUE(has_source(c[0], BoundarySource::Repetition));
}

// Beats outside the take get no value; inside, the values are motion::repetition_change at
// the beats' frames (mocap frame = (audio time - offset) * fps).
TEST(RepetitionCue, ReadsTheChangeAtTheGridBeatsOnTheMocapClock) {
    const auto g = test::grid_120(40);  // beats every 0.5 s from 0
    const auto shape = test::figure_sequence("ABCADB", 4, 50);  // 24 beats of 50 frames at 100 fps
    const fusion::Timeline tl{100.0, shape.frame_count(), 2.0};  // frame 0 at beat 4
    const auto by_beat = fusion::repetition_by_beat(g, shape, tl, {});
    ASSERT_EQ(by_beat.size(), g.beats.size());
    for (std::size_t b = 0; b < 4; ++b) EXPECT_LT(by_beat[b], 0.0) << "beat " << b;
    for (std::size_t b = 29; b < g.beats.size(); ++b) EXPECT_LT(by_beat[b], 0.0) << "beat " << b;
    std::vector<double> frames;
    for (std::size_t b = 4; b <= 28; ++b) frames.push_back(50.0 * static_cast<double>(b - 4));
    const auto direct = motion::repetition_change(shape, frames);
    for (std::size_t b = 4; b <= 28; ++b) EXPECT_DOUBLE_EQ(by_beat[b], direct[b - 4]) << "beat " << b;
    EXPECT_GT(by_beat[4 + 16], 0.65);  // figure A's second time ends at its beat 16

    motion::ShapeTrack empty;
    for (double v : fusion::repetition_by_beat(g, empty, tl, {})) EXPECT_LT(v, 0.0);
}

// End to end through segment(): the edges of the repeated figures are beats 4, 16 and 20. 16 is
// an 8-count anyway; okada's hand-set rules add 4 and 20, the mid-8-count bar lines, and the
// paper's rules do not.
TEST(RepetitionCue, OkadaRulesCutAtTheEdgesOfRepeatedFiguresAndThePaperDoesNot) {
    const auto g = test::grid_120(40);
    auto mc = test::empty_candidates(1201);
    mc.shape = test::figure_sequence("ABCADB", 4, 50);  // 24 beats from audio 0 s
    const fusion::Timeline tl{100.0, mc.shape.frame_count(), 0.0};
    fusion::SegmentParams rules;
    rules.learned_decision = false;
    const auto okada = fusion::segment(g, mc, tl, fusion::Method::Okada, rules);
    std::vector<std::size_t> repetition;
    for (const auto& b : okada.boundaries)
        if (test::has(b, BoundarySource::Repetition)) repetition.push_back(*b.beat);
    EXPECT_EQ(repetition, (std::vector<std::size_t>{4, 20}));
    const auto paper = fusion::segment(g, mc, tl, fusion::Method::OkadaPaper);
    for (const auto& b : paper.boundaries) EXPECT_FALSE(test::has(b, BoundarySource::Repetition));
}

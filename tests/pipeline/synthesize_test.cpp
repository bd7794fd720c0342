// SPDX-License-Identifier: GPL-3.0-or-later
// synthesize called directly: the generated sample, segmented by run_segmentation, is the
// library; a silent grid and the sample's own song are the targets.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "choreoseg/pipeline/synthesize.h"
#include "generated_take.h"

namespace choreoseg::pipeline {
namespace {

using test::generated_take;

std::vector<fusion::LibraryDance> sample_library() {
    SegmentRequest r;
    r.mocap.path = generated_take().bvh;
    r.audio = generated_take().wav;
    r.offset_s = generated_take().options.offset_s;
    const auto seg = run_segmentation(r);
    fusion::LibraryDance d;
    d.bvh_path = generated_take().bvh;
    d.segments_path = "(in memory)";
    d.bvh = motion::read_bvh(d.bvh_path);
    d.grid = seg.music.grid;
    d.offset_s = seg.offset_s;
    d.segments = seg.segmentation.segments;
    return {d};
}

SynthRequest silent_target(double bpm, std::size_t beats) {
    SynthRequest r;
    r.library = "sample";
    r.bpm = bpm;
    r.beats = beats;
    return r;
}

TEST(Synthesize, ASilentGridIsFilledSlotBySlotAndTheDanceLastsItsBeats) {
    const auto r = silent_target(128.0, 32);
    const auto out = synthesize(r, sample_library());
    EXPECT_EQ(out.target.source, GridSource::Hand);
    EXPECT_EQ(out.target_name, "--bpm 128 --beats 32");
    std::size_t beats = 0;
    for (const auto& s : out.slots) beats += s.beats;
    EXPECT_EQ(beats, 32u);
    EXPECT_FALSE(out.plan.pieces.empty());
    // The dance runs from the offset to the last slot's end: 32 beats at 128 BPM.
    const double dance_s = static_cast<double>(out.dance.bvh.frames.rows()) / out.dance.bvh.fps();
    EXPECT_NEAR(dance_s, 32 * 60.0 / 128.0, 2.0 / out.dance.bvh.fps());
}

TEST(Synthesize, TheSongsGridIsHeardAndItsTrackerNamed) {
    SynthRequest r;
    r.library = "sample";
    r.audio = generated_take().wav;
    const auto out = synthesize(r, sample_library());
    EXPECT_EQ(out.target.source, GridSource::Audio);
    EXPECT_EQ(out.target.tracker, "choreoseg");
    EXPECT_EQ(out.target_name, generated_take().wav);
    ASSERT_FALSE(out.slots.empty());
    EXPECT_NEAR(out.slots.front().start_s, generated_take().options.first_beat_s, 0.05);
}

TEST(Synthesize, ATargetThatIsNeitherSongNorWholeGridIsAUsageError) {
    SynthRequest neither;
    EXPECT_THROW(check_synth_target(neither), UsageError);
    auto both = silent_target(120.0, 8);
    both.audio = generated_take().wav;
    EXPECT_THROW(check_synth_target(both), UsageError);
    try {
        check_synth_target(silent_target(120.0, 0));
        FAIL() << "expected UsageError";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.option(), "--beats");
    }
}

TEST(Synthesize, AnOffsetPastEveryBeatIsAnInputErrorNamingTheTarget) {
    auto r = silent_target(120.0, 8);
    r.offset_s = 60.0;
    try {
        synthesize(r, sample_library());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("--bpm 120 --beats 8: no beats after --offset", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace choreoseg::pipeline

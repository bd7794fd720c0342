// SPDX-License-Identifier: GPL-3.0-or-later
// A flag either changes the result or is refused with exit 2 and the reason, the same way
// in segment, report, plot and batch. The inputs need not exist: the flags are judged first.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/test_support.h"

using choreoseg::test::run_cli;

namespace {

void expect_refused(const std::vector<std::string>& args, const std::string& flag) {
    const auto r = run_cli(args);
    std::string shown;
    for (const auto& a : args) shown += a + " ";
    EXPECT_EQ(r.exit_code, 2) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << shown << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << shown;
}

// Exit 1 (the missing file), not 2: the flags themselves were accepted.
void expect_accepted(const std::vector<std::string>& args) {
    const auto r = run_cli(args);
    std::string shown;
    for (const auto& a : args) shown += a + " ";
    EXPECT_EQ(r.exit_code, 1) << shown << "\n" << r.err;
}

}  // namespace

TEST(IgnoredFlags, FirstBeatWithAHeardOrReadGridIsRefused) {
    for (const char* sub : {"segment", "report", "plot"}) {
        expect_refused({sub, "no.bvh", "--audio", "no.wav", "--first-beat", "1.5"}, "--first-beat");
        expect_refused({sub, "no.bvh", "--grid", "no.json", "--first-beat", "1.5"}, "--first-beat");
        expect_accepted({sub, "no.bvh", "--bpm", "120", "--first-beat", "1.5"});
    }
}

TEST(IgnoredFlags, GridFileSettingsAndTrackerWithoutAudioAreRefused) {
    expect_refused({"segment", "no.bvh", "--grid", "no.json", "--bpm", "120"}, "--bpm");
    expect_refused({"segment", "no.bvh", "--grid", "no.json", "--meter", "3"}, "--meter");
    expect_refused({"segment", "no.bvh", "--bpm", "120", "--tracker", "aubio"}, "--tracker");
    expect_accepted({"segment", "no.bvh", "--audio", "no.wav", "--tracker", "aubio", "--bpm", "120"});
}

// The tracker's tunables come from its parameter table: they tune how --audio is heard.
TEST(IgnoredFlags, TrackerTunablesNeedTheSongTheyTune) {
    for (const char* sub : {"segment", "report", "plot"}) {
        expect_refused({sub, "no.bvh", "--bpm", "120", "--novelty-smooth-s", "0.05"}, "--novelty-smooth-s");
        expect_refused({sub, "no.bvh", "--bpm", "120", "--min-bpm", "80"}, "--min-bpm");
        expect_accepted({sub, "no.bvh", "--audio", "no.wav", "--min-onset-flux", "1", "--max-bpm", "200"});
    }
    expect_refused({"report", "no.bvh", "--segments", "s.json", "--audio", "no.wav", "--min-periodicity", "0.2"},
                   "--min-periodicity");
}

TEST(IgnoredFlags, OffsetRangeNeedsAutoOffset) {
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--offset-range", "5"}, "--offset-range");
    expect_refused({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--offset-range", "5"}, "--offset-range");
    expect_accepted({"segment", "no.bvh", "--audio", "no.wav", "--auto-offset", "--offset-range", "5"});
}

TEST(IgnoredFlags, TunablesOfAnotherMethodAreRefused) {
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "okada-paper", "--min-segment-beats", "8"},
                   "--min-segment-beats");
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "beats8", "--snap-window-beats", "0.1"},
                   "--snap-window-beats");
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "symmetry",
                    "--footstep-min-equal-intervals", "3"},
                   "--footstep-min-equal-intervals");
    expect_refused({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--method", "beats4", "--repetition-threshold", "0.5"},
                   "--repetition-threshold");
    // Every okada row of the segmentation table, not a list beside it: the learned decision's too.
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "beats8", "--min-confidence", "0.5"},
                   "--min-confidence");
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "okada-paper", "--no-learned-decision"},
                   "--learned-decision");
    expect_refused({"segment", "no.bvh", "--audio", "no.wav", "--method", "okada-paper", "--learned-decision", "false"},
                   "--learned-decision");
    expect_refused({"plot", "no.bvh", "--audio", "no.wav", "--method", "shiratori", "--boundaries", "8"},
                   "--boundaries");
    expect_accepted({"segment", "no.bvh", "--audio", "no.wav", "--min-segment-beats", "8"});
    expect_accepted({"segment", "no.bvh", "--audio", "no.wav", "--min-confidence", "0.5"});
    expect_accepted({"segment", "no.bvh", "--audio", "no.wav", "--method", "footsteps",
                     "--footstep-min-equal-intervals", "3"});
}

TEST(IgnoredFlags, SegmentationSettingsBesideSegmentsFileAreRefused) {
    for (const char* sub : {"report", "plot"}) {
        expect_refused({sub, "no.bvh", "--segments", "s.json", "--method", "beats8"}, "--method");
        expect_refused({sub, "no.bvh", "--segments", "s.json", "--offset", "2"}, "--offset");
        expect_refused({sub, "no.bvh", "--segments", "s.json", "--min-segment-beats", "4"}, "--min-segment-beats");
        expect_refused({sub, "no.bvh", "--audio", "no.wav", "--tolerance-beats", "1"}, "--tolerance-beats");
        expect_accepted({sub, "no.bvh", "--segments", "s.json", "--audio", "no.wav"});
    }
    expect_refused({"report", "no.bvh", "--bpm", "120", "--embed-audio"}, "--embed-audio");
}

TEST(IgnoredFlags, BatchRefusesSegmentSettingsInBeatsOnlyAndEverythingBesideMerge) {
    expect_refused({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--beats-only", "--method", "beats8"}, "--method");
    expect_refused({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--beats-only", "--min-segment-beats", "8"},
                   "--min-segment-beats");
    expect_refused({"batch", "--merge", "a", "--out", "/nonexistent-choreoseg/out", "--jobs", "3"}, "--jobs");
    expect_refused({"batch", "--merge", "a", "--out", "/nonexistent-choreoseg/out", "--resume"}, "--resume");
    expect_accepted({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--beats-only", "--bpm-tolerance", "3"});
}

TEST(IgnoredFlags, CountingWithTheDancerNeedsASongToCount) {
    for (const char* sub : {"segment", "report", "plot"}) {
        for (const char* flag : {"--count-with-dancer", "--no-count-with-dancer"}) {
            expect_refused({sub, "no.bvh", flag}, "--count-with-dancer");
            expect_refused({sub, "no.bvh", "--grid", "no.json", flag}, "--count-with-dancer");
            expect_refused({sub, "no.bvh", "--bpm", "120", flag}, "--count-with-dancer");
            expect_accepted({sub, "no.bvh", "--audio", "no.wav", flag});
        }
    }
    expect_refused({"batch", "no-dir", "--out", "/nonexistent-choreoseg/out", "--beats-only", "--no-count-with-dancer"},
                   "--count-with-dancer");
}

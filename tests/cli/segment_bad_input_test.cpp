// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment` on input it cannot use: one line naming the file, exit 1, no output file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "segment_fixture.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
namespace fs = std::filesystem;

namespace {
void expect_refused(const choreoseg::test::CliResult& r, const std::string& names,
                    const std::string& says) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
    EXPECT_TRUE(r.out.empty());
}
}  // namespace

TEST(SegmentBadInput, OffsetBeyondTheAudio) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "dance.bvh", choreoseg::test::stepping_dancer(200));
    choreoseg::test::write_click_wav(d / "song.wav", 6.0, 120.0);
    const auto out = d / "seg.json";
    const auto r = run_cli({"segment", (d / "dance.bvh").string(), "--audio",
                            (d / "song.wav").string(), "--offset", "7", "-o", out.string()});
    expect_refused(r, (d / "song.wav").string(), "outside the audio");
    EXPECT_FALSE(fs::exists(out));
    // A take that ends before the music starts is refused too.
    expect_refused(run_cli({"segment", (d / "dance.bvh").string(), "--audio",
                            (d / "song.wav").string(), "--offset", "-10"}),
                   (d / "song.wav").string(), "outside the audio");
}

TEST(SegmentBadInput, AudioShorterThanTheTakeWarnsAndSegmentsWhatItHears) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "dance.bvh",
                                    choreoseg::test::stepping_dancer(600));  // 12 s
    choreoseg::test::write_click_wav(d / "song.wav", 6.0, 120.0, 0.5);
    const auto r = run_cli({"segment", (d / "dance.bvh").string(), "--audio",
                            (d / "song.wav").string(), "--method", "beats8"});
    ASSERT_EQ(r.exit_code, 0)
        << r.err;  // documented: a warning, and no beat boundaries past the music
    EXPECT_NE(r.err.find((d / "song.wav").string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ends before the take"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& b : j["boundaries"]) EXPECT_LE(b["audio_time_s"].get<double>(), 6.0);
    EXPECT_EQ(j["segments"].back()["end_frame"], 599);
}

TEST(SegmentBadInput, NoBeatsInTheMusic) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "dance.bvh", choreoseg::test::stepping_dancer(200));
    choreoseg::test::write_click_wav(d / "silence.wav", 6.0, 0.0);
    expect_refused(
        run_cli({"segment", (d / "dance.bvh").string(), "--audio", (d / "silence.wav").string()}),
        (d / "silence.wav").string(), "no beats");
}

TEST(SegmentBadInput, MissingBodyRoles) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "legs.bvh",
                                    choreoseg::test::stepping_dancer(100, 50.0, false));
    const auto r = run_cli({"segment", (d / "legs.bvh").string(), "--bpm", "120"});
    expect_refused(r, (d / "legs.bvh").string(), "left_elbow");
    EXPECT_NE(r.err.find("--joint"), std::string::npos) << r.err;
}

TEST(SegmentBadInput, SingleFrameTake) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "one.bvh", choreoseg::test::stepping_dancer(1));
    expect_refused(run_cli({"segment", (d / "one.bvh").string(), "--bpm", "120"}),
                   (d / "one.bvh").string(), "at least 2");
}

TEST(SegmentBadInput, UnreadableMocapAndBadJoint) {
    TempDir d;
    choreoseg::test::write_file(d / "broken.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n");
    const auto r = run_cli({"segment", (d / "broken.bvh").string(), "--bpm", "120"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find((d / "broken.bvh").string()), std::string::npos) << r.err;
    choreoseg::test::write_bvh_file(d / "dance.bvh", choreoseg::test::stepping_dancer(100));
    EXPECT_EQ(
        run_cli({"segment", (d / "dance.bvh").string(), "--bpm", "120", "--joint", "nonsense"})
            .exit_code,
        2);
}

TEST(SegmentBadInput, ClipsNeedBvhAndBothAudioAndGridIsAUsageError) {
    TempDir d;
    choreoseg::test::write_bvh_file(d / "dance.bvh", choreoseg::test::stepping_dancer(100));
    choreoseg::test::write_click_wav(d / "song.wav", 3.0, 120.0);
    choreoseg::test::write_file(d / "grid.json", R"({"beats": [0, 0.5, 1.0]})");
    EXPECT_EQ(run_cli({"segment", (d / "dance.bvh").string(), "--audio", (d / "song.wav").string(),
                       "--grid", (d / "grid.json").string()})
                  .exit_code,
              2);
    choreoseg::test::write_file(d / "bad_grid.json", R"({"beats": [1.0, 0.5]})");
    expect_refused(
        run_cli({"segment", (d / "dance.bvh").string(), "--grid", (d / "bad_grid.json").string()}),
        (d / "bad_grid.json").string(), "beats");
}

// SPDX-License-Identifier: GPL-3.0-or-later
// The beat seen in the dancer end to end: `beats --mocap`, `segment` without a soundtrack,
// `--grid-from`, the sync report, beats-against-beats --auto-offset, and Dance-with-Melody
// takes on their config.json clock.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "segment_fixture.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json sample_truth() { return json::parse(choreoseg::test::read_file(choreoseg::test::sample_dir() / "truth.json")); }

std::size_t lines(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}
}  // namespace

TEST(BeatsMocap, TheSamplesDancerGivesItsSongsTempo) {
    const auto r = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["tracker"], "motion");
    EXPECT_FALSE(j.contains("audio"));
    EXPECT_EQ(j["mocap"]["format"], "bvh");
    EXPECT_NEAR(j["mocap"]["fps"].get<double>(), 60.0, 1e-6);
    const double bpm = sample_truth()["tempo"]["bpm"].get<double>();
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), bpm, 0.002 * bpm);
    EXPECT_EQ(j["meter"], 4);
    ASSERT_GT(j["beats"].size(), 40u);
    EXPECT_EQ(j["downbeats"].size() * 4, j["beats"].size() + (4 - j["beats"].size() % 4) % 4);
}

TEST(BeatsMocap, TextFormatsCountTheBar) {
    const auto r = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--format", "beats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(r.out);
    double t = 0, last = -1;
    int pos = 0, n = 0;
    while (in >> t >> pos) {
        EXPECT_GT(t, last);
        EXPECT_GE(pos, 1);
        EXPECT_LE(pos, 4);
        last = t;
        ++n;
    }
    EXPECT_GT(n, 40);
    const auto labels = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--format", "labels"});
    ASSERT_EQ(labels.exit_code, 0);
    EXPECT_EQ(lines(labels.out), static_cast<std::size_t>(n));
}

TEST(BeatsMocap, TextFormatNamesTheTakeAndTheMotionTracker) {
    const auto r = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--format", "text"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find('{'), std::string::npos) << r.out;  // a table, not JSON
    EXPECT_NE(r.out.find("take    "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(motion)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("meter 4"), std::string::npos) << r.out;
}

TEST(BeatsMocap, FpsOverrideScalesTheTempo) {
    // The same frames played at half the rate dance at half the tempo.
    const auto r = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--fps", "30", "--min-bpm", "40"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["mocap"]["fps_source"], "--fps");
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 60.0, 0.2);
}

// The sample's dancer starts on count one and repeats figures of whole bars: the figures' edges
// agree with the start (rule "start", evidence above the threshold); with the repetition rule
// off the evidence is not measured.
TEST(BeatsMocap, CountOneSaysWhichRulePutIt) {
    const std::string take = (choreoseg::test::sample_dir() / "dance.bvh").string();
    const auto r = run_cli({"beats", "--mocap", take});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_TRUE(j.contains("count_one")) << r.out;
    EXPECT_EQ(j["count_one"]["rule"], "start");
    EXPECT_GE(j["count_one"]["repetition_z"].get<double>(), 2.0);
    const auto off = run_cli({"beats", "--mocap", take, "--count-one-min-repetition-z", "0"});
    ASSERT_EQ(off.exit_code, 0) << off.err;
    const auto k = json::parse(off.out);
    EXPECT_EQ(k["count_one"]["rule"], "start");
    EXPECT_EQ(k["count_one"]["repetition_z"].get<double>(), 0.0);
    EXPECT_EQ(k["eight_counts"], j["eight_counts"]);
    const auto bad = run_cli({"beats", "--mocap", take, "--count-one-min-repetition-z", "-1"});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
}

TEST(BeatsMocap, UsageErrors) {
    const auto both = run_cli({"beats", (choreoseg::test::sample_dir() / "song.wav").string(), "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string()});
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_EQ(lines(both.err), 1u) << both.err;
    const auto none = run_cli({"beats"});
    EXPECT_EQ(none.exit_code, 2);
    const auto bpm = run_cli({"beats", "--mocap", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--bpm", "120"});
    EXPECT_EQ(bpm.exit_code, 2);
    const auto missing = run_cli({"beats", "--mocap", "/nonexistent/take.bvh"});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("/nonexistent/take.bvh"), std::string::npos);
}

// A body that never moves has no beat: tempo null, no beats, and a line on stderr; `segment`
// with nothing else to go on refuses with one line naming the file.
TEST(BeatsMocap, AStandingTakeHasNoBeat) {
    TempDir d;
    auto doc = choreoseg::test::stepping_dancer(1500, 50.0);
    doc.frames.setZero();
    const auto path = (d / "still.bvh").string();
    std::ostringstream out;
    choreoseg::motion::write_bvh(doc, out);
    choreoseg::test::write_file(path, out.str());
    const auto r = run_cli({"beats", "--mocap", path});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_TRUE(j["tempo"].is_null());
    EXPECT_TRUE(j["beats"].empty());
    EXPECT_EQ(j["no_beat_reason"], "the body is still");
    EXPECT_NE(r.err.find("no beat in the motion"), std::string::npos);
    const auto s = run_cli({"segment", path});
    EXPECT_EQ(s.exit_code, 1);
    EXPECT_EQ(lines(s.err), 1u) << s.err;
    EXPECT_NE(s.err.find(path), std::string::npos);
}

TEST(SegmentMotionGrid, WithoutASoundtrackTheMotionGridIsUsedAndSaidSo) {
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("segmenting on the beat seen in the motion"), std::string::npos) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["grid_source"], "motion");
    EXPECT_EQ(j["grid"]["tracker"], "motion");
    EXPECT_TRUE(j["audio"].is_null());
    EXPECT_FALSE(j.contains("sync"));
    EXPECT_GT(j["segments"].size(), 5u);
    // Every boundary but the take's ends sits on a motion beat.
    for (const auto& b : j["boundaries"]) EXPECT_TRUE(b["beat"].is_number() || b["sources"].size() > 0);
}

TEST(SegmentMotionGrid, TheSamplesDancerFollowsItsSong) {
    const auto t = sample_truth();
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio", (choreoseg::test::sample_dir() / "song.wav").string(),
                            "--offset", std::to_string(t["offset_s"].get<double>())});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_TRUE(j.contains("sync"));
    const auto& s = j["sync"];
    EXPECT_EQ(s["follows_audio"], true) << s.dump();
    EXPECT_NEAR(s["ratio"].get<double>(), 1.0, 0.005);
    EXPECT_NEAR(s["offset_s"].get<double>(), t["offset_s"].get<double>(), 0.02);
    EXPECT_EQ(j["grid_source"], "audio");
    EXPECT_EQ(r.err.find("does not follow"), std::string::npos) << r.err;
}

TEST(SegmentMotionGrid, GridFromMotionWithAudioSegmentsOnTheDancersGrid) {
    const auto t = sample_truth();
    const double offset = t["offset_s"].get<double>();
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio", (choreoseg::test::sample_dir() / "song.wav").string(),
                            "--offset", std::to_string(offset), "--grid-from", "motion"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["grid_source"], "motion");
    EXPECT_TRUE(j.contains("sync"));
    // The dancer's beats laid on the audio clock: the song's beats, within a frame or two.
    const auto& beats = j["grid"]["beats"];
    ASSERT_GT(beats.size(), 10u);
    for (const auto& b : beats) {
        const double x = (b.get<double>() - t["first_beat_s"].get<double>()) / 0.5;
        EXPECT_NEAR(x, std::round(x), 0.1) << b;
    }
    const auto bad = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--grid-from", "audio"});
    EXPECT_EQ(bad.exit_code, 2);
}

// Beats against beats: the sample's offset from its song, within 10 ms (docs/motion-grid.md).
TEST(SegmentMotionGrid, AutoOffsetAlignsTheBeats) {
    const auto t = sample_truth();
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio", (choreoseg::test::sample_dir() / "song.wav").string(),
                            "--auto-offset"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    const auto& e = j["offset_estimate"];
    EXPECT_EQ(e["method"], "beats");
    EXPECT_EQ(e["accepted"], true) << e.dump();
    EXPECT_NEAR(j["offset_s"].get<double>(), t["offset_s"].get<double>(), 0.010) << e.dump();
    EXPECT_GE(std::fabs(e["runner_up_offset_s"].get<double>() - e["offset_s"].get<double>()), 0.25 - 1e-6);
}

// Dance with Melody: config.json gives both clocks, and the heard mp3 does not line up with
// the beat-normalised motion, which the sync reports and stderr says once.
TEST(SegmentMotionGrid, DanceWithMelodyReadsItsConfigAndDoesNotFollowItsMp3) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "dance_with_melody/DANCE_C_2");
    const auto skel = (dir / "skeletons.json").string();
    const auto r = run_cli({"segment", skel});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["mocap"]["fps_source"], "config.json");
    EXPECT_EQ(j["mocap"]["offset_source"], "config.json");
    // JSON keeps 6 significant digits of a frame rate (README, Output).
    EXPECT_NEAR(j["mocap"]["fps"].get<double>(), 2000.0 * 25 / 1900, 1e-4);
    EXPECT_NEAR(j["offset_s"].get<double>(), 156.0 / 25, 1e-9);
    EXPECT_NEAR(j["grid"]["tempo"]["bpm"].get<double>(), 126.32, 0.02 * 126.32);
    // A flag overrides the config.
    const auto f = json::parse(run_cli({"segment", skel, "--fps", "25", "--offset", "0"}).out);
    EXPECT_EQ(f["mocap"]["fps_source"], "--fps");
    EXPECT_EQ(f["mocap"]["offset_source"], "--offset");
    EXPECT_EQ(f["offset_s"], 0.0);

    const auto a = run_cli({"segment", skel, "--audio", (dir / "audio.mp3").string()});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto s = json::parse(a.out)["sync"];
    EXPECT_EQ(s["follows_audio"], false) << s.dump();
    std::size_t warnings = 0;
    for (std::size_t at = a.err.find("does not follow the music"); at != std::string::npos;
         at = a.err.find("does not follow the music", at + 1))
        ++warnings;
    EXPECT_EQ(warnings, 1u) << a.err;
    EXPECT_NE(a.err.find("heard grid"), std::string::npos) << a.err;
}

TEST(SegmentMotionGrid, ABrokenConfigJsonIsAOneLineError) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "dance_with_melody/DANCE_W_1/skeletons.json");
    TempDir d;
    fs::copy_file(dir, d / "skeletons.json");
    choreoseg::test::write_file(d / "config.json", "{\"start_position\": 10}");
    const auto r = run_cli({"segment", (d / "skeletons.json").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find((d / "config.json").string()), std::string::npos) << r.err;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Segment-mode batch on the bundled sample (data/sample): a good row scored against its
// truth, a wrong manual BPM, a corrupt dance and a missing song; the result of the good
// row is what `choreoseg segment` prints for the same inputs. (The 200-item generated set
// runs in tools/bench/bench_batch.sh.)
#include <gtest/gtest.h>

#include "batch_fixture.h"

using namespace choreoseg::test;
namespace fs = std::filesystem;

TEST(BatchSegment, SampleRowsEndWithTheRightStatuses) {
    const fs::path sample = source_dir() / "data" / "sample";
    ASSERT_TRUE(fs::exists(sample / "dance.bvh")) << "the committed sample is missing";
    TempDir tmp;
    const double offset = load_json(sample / "truth.json")["offset_s"].get<double>();
    write_file(tmp / "broken.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n");
    const std::string s = sample.string();
    const std::string off = std::to_string(offset);
    write_file(tmp / "m.csv", "id,mocap,audio,offset_s,check_bpm,truth\n"
                              "good," + s + "/dance.bvh," + s + "/song.wav," + off + ",120," + s + "/truth.json\n"
                              "wrong_bpm," + s + "/dance.bvh," + s + "/song.wav," + off + ",80,\n"
                              "broken,broken.bvh," + s + "/song.wav,,,\n"
                              "no_song," + s + "/dance.bvh,no-song.wav,,,\n");
    const auto r = run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "out").string(), "-j", "2"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const auto summary = load_json(tmp / "out" / "summary.json");
    ASSERT_EQ(summary["items"].size(), 4u);
    const auto& good = summary["items"][0];
    EXPECT_EQ(good["status"], "ok") << good;
    EXPECT_NEAR(good["tempo_bpm"].get<double>(), 120.0, 2.4);
    EXPECT_EQ(good["bpm_relation"], "same");
    EXPECT_GE(good["f1"].get<double>(), 0.9) << good;
    EXPECT_GT(good["segments"].get<int>(), 4);
    EXPECT_EQ(summary["items"][1]["status"], "bpm_mismatch");
    EXPECT_EQ(summary["items"][1]["bpm_relation"], "three_halves");
    EXPECT_EQ(summary["items"][2]["status"], "failed");
    EXPECT_NE(summary["items"][2]["error"].get<std::string>().find("broken.bvh"), std::string::npos);
    EXPECT_EQ(summary["items"][3]["status"], "failed");
    EXPECT_NE(summary["items"][3]["error"].get<std::string>().find("no-song.wav"), std::string::npos);
    EXPECT_DOUBLE_EQ(summary["aggregate"]["mean_f1"].get<double>(), good["f1"].get<double>());

    // The batch result is the segment command's output for the same inputs.
    const auto seg = run_cli({"segment", s + "/dance.bvh", "--audio", s + "/song.wav", "--offset", off});
    ASSERT_EQ(seg.exit_code, 0) << seg.err;
    const auto mine = load_json(tmp / "out" / "good.segments.json");
    const auto theirs = nlohmann::json::parse(seg.out);
    EXPECT_EQ(mine["boundaries"], theirs["boundaries"]);
    EXPECT_EQ(mine["segments"], theirs["segments"]);
    EXPECT_EQ(mine["grid"]["beats"], theirs["grid"]["beats"]);
    EXPECT_EQ(mine["method"], theirs["method"]);
    EXPECT_EQ(mine["grid"]["check_bpm"]["agrees"], true);

    // --resume recalls the row from the file, F1 included.
    const auto again = run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "out").string(), "--resume", "-q"});
    EXPECT_EQ(again.exit_code, 1);
    const auto resumed = load_json(tmp / "out" / "summary.json");
    EXPECT_EQ(resumed["run"]["resumed"], 2);
    EXPECT_EQ(comparable_items(resumed), comparable_items(summary));
}

// A take without its soundtrack (the paper's setting, e.g. the Perfume captures) is segmented
// on a grid built from the row's bpm and first_beat_s, exactly as `segment --bpm --first-beat`.
TEST(BatchSegment, RowWithoutAudioUsesTheHandGridOfItsBpmAndFirstBeat) {
    const fs::path sample = source_dir() / "data" / "sample";
    TempDir tmp;
    const std::string s = sample.string();
    const auto truth = load_json(sample / "truth.json");
    const double tempo = truth["tempo"]["bpm"].get<double>();
    const std::string bpm = std::to_string(tempo);
    const std::string first = std::to_string(truth["first_beat_s"].get<double>());
    write_file(tmp / "m.csv", "id,mocap,audio,bpm,first_beat_s\nhand," + s + "/dance.bvh,," + bpm + "," + first + "\n");
    const auto r = run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "out").string(), "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto mine = load_json(tmp / "out" / "hand.segments.json");
    EXPECT_TRUE(mine["audio"].is_null());
    const auto seg = run_cli({"segment", s + "/dance.bvh", "--bpm", bpm, "--first-beat", first});
    ASSERT_EQ(seg.exit_code, 0) << seg.err;
    const auto theirs = nlohmann::json::parse(seg.out);
    EXPECT_EQ(mine["boundaries"], theirs["boundaries"]);
    EXPECT_EQ(mine["grid"]["beats"], theirs["grid"]["beats"]);
    const auto summary = load_json(tmp / "out" / "summary.json");
    EXPECT_NEAR(summary["items"][0]["tempo_bpm"].get<double>(), tempo, 1e-6);
}

// A row's first_downbeat_s pins the heard 8-counts, exactly as `segment --first-downbeat`.
TEST(BatchSegment, FirstDownbeatColumnPinsTheHeardEightCountsAsSegmentDoes) {
    const fs::path sample = source_dir() / "data" / "sample";
    TempDir tmp;
    const std::string s = sample.string();
    const auto truth = load_json(sample / "truth.json");
    const std::string offset = std::to_string(truth["offset_s"].get<double>());
    // A beat of the song that does not start an 8-count when heard: the 8-count start plus a beat.
    const double beat_s = 60.0 / truth["tempo"]["bpm"].get<double>();
    const std::string one = std::to_string(truth["first_beat_s"].get<double>() + beat_s);
    write_file(tmp / "m.csv", "id,mocap,audio,offset_s,first_downbeat_s\npinned," + s + "/dance.bvh," + s +
                                  "/song.wav," + offset + "," + one + "\n");
    const auto r = run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "out").string(), "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto mine = load_json(tmp / "out" / "pinned.segments.json");
    const auto seg = run_cli({"segment", s + "/dance.bvh", "--audio", s + "/song.wav", "--offset", offset,
                              "--first-downbeat", one});
    ASSERT_EQ(seg.exit_code, 0) << seg.err;
    const auto theirs = nlohmann::json::parse(seg.out);
    EXPECT_EQ(mine["grid"]["eight_counts"], theirs["grid"]["eight_counts"]);
    EXPECT_EQ(mine["boundaries"], theirs["boundaries"]);
    const auto free = run_cli({"segment", s + "/dance.bvh", "--audio", s + "/song.wav", "--offset", offset});
    ASSERT_EQ(free.exit_code, 0) << free.err;
    EXPECT_NE(nlohmann::json::parse(free.out)["grid"]["eight_counts"], mine["grid"]["eight_counts"]);
}

// --auto-offset and the segment tunables reach every item: the offset is found near the
// sample's true one, and a tunable changes the result exactly as it does for `segment`.
TEST(BatchSegment, AutoOffsetAndTunablesApplyToEveryItem) {
    const fs::path sample = source_dir() / "data" / "sample";
    TempDir tmp;
    const std::string s = sample.string();
    const auto truth = load_json(sample / "truth.json");
    const double offset = truth["offset_s"].get<double>();
    const double beat_s = 60.0 / truth["tempo"]["bpm"].get<double>();
    write_file(tmp / "m.csv", "id,mocap,audio\nauto," + s + "/dance.bvh," + s + "/song.wav\n");
    const auto r = run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "out").string(), "-q",
                            "--auto-offset", "--offset-range", "2", "--min-segment-beats", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto mine = load_json(tmp / "out" / "auto.segments.json");
    EXPECT_NEAR(mine["offset_s"].get<double>(), offset, beat_s / 2) << mine["offset_estimate"];
    EXPECT_EQ(mine["parameters"]["min_segment_beats"], 0.0);
    EXPECT_EQ(mine["parameters"]["auto_offset"], true);
    const auto seg = run_cli({"segment", s + "/dance.bvh", "--audio", s + "/song.wav", "--auto-offset",
                              "--offset-range", "2", "--min-segment-beats", "0"});
    ASSERT_EQ(seg.exit_code, 0) << seg.err;
    EXPECT_EQ(mine["boundaries"], nlohmann::json::parse(seg.out)["boundaries"]);
}

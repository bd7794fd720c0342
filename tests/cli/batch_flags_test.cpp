// SPDX-License-Identifier: GPL-3.0-or-later
// The `segment` flags batch takes for every item (--fps, --joint, --tracker, --meter,
// --clips) and --resume re-running an item whose settings changed, end to end.
#include <gtest/gtest.h>

#include "batch_fixture.h"

using namespace choreoseg::test;
namespace fs = std::filesystem;

namespace {

// One take without audio, on a hand grid, in a manifest.
fs::path hand_manifest(const fs::path& dir) {
    const fs::path sample = source_dir() / "data" / "sample";
    const auto truth = load_json(sample / "truth.json");
    const std::string bpm = std::to_string(truth["tempo"]["bpm"].get<double>());
    const std::string first = std::to_string(truth["first_beat_s"].get<double>());
    write_file(dir / "m.csv", "id,mocap,audio,bpm,first_beat_s\nhand," + (sample / "dance.bvh").string() + ",," +
                                  bpm + "," + first + "\n");
    return dir / "m.csv";
}

}  // namespace

TEST(BatchFlags, FpsMeterAndClipsApplyToEveryItem) {
    TempDir tmp;
    const auto m = hand_manifest(tmp.path());
    const auto r = run_cli({"batch", m.string(), "--out", (tmp / "out").string(), "-q", "--fps", "30", "--meter",
                            "3", "--clips", (tmp / "clips").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto result = load_json(tmp / "out" / "hand.segments.json");
    EXPECT_EQ(result["mocap"]["fps"].get<double>(), 30.0);
    EXPECT_EQ(result["grid"]["meter"].get<int>(), 3);
    ASSERT_TRUE(fs::exists(tmp / "clips" / "hand" / "clips.csv"));
    const auto index = read_file(tmp / "clips" / "hand" / "clips.csv");
    std::size_t rows = 0;
    for (char c : index) rows += c == '\n';
    EXPECT_EQ(rows, result["segments"].size() + 1);
}

TEST(BatchFlags, ResumeRerunsWhenASettingChangesAndSaysSo) {
    TempDir tmp;
    const auto m = hand_manifest(tmp.path());
    const std::string out = (tmp / "out").string();
    ASSERT_EQ(run_cli({"batch", m.string(), "--out", out, "-q", "--min-segment-beats", "8"}).exit_code, 0);
    const auto eight = load_json(tmp / "out" / "hand.segments.json");
    const auto again = run_cli({"batch", m.string(), "--out", out, "--resume"});
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_NE(again.err.find("1 rerun"), std::string::npos) << again.err;
    const auto summary = load_json(tmp / "out" / "summary.json");
    EXPECT_EQ(summary["run"]["resumed"], 0);
    EXPECT_EQ(summary["items"][0]["note"], "rerun: parameters changed");
    const auto two = load_json(tmp / "out" / "hand.segments.json");
    EXPECT_EQ(two["parameters"]["min_segment_beats"].get<double>(), 2.0);
    EXPECT_EQ(eight["parameters"]["min_segment_beats"].get<double>(), 8.0);
    // Unchanged settings: recalled.
    ASSERT_EQ(run_cli({"batch", m.string(), "--out", out, "--resume", "-q"}).exit_code, 0);
    EXPECT_EQ(load_json(tmp / "out" / "summary.json")["run"]["resumed"], 1);
}

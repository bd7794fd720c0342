// SPDX-License-Identifier: GPL-3.0-or-later
// `segment --clips DIR`: the clips, their index clips.csv, and a second run replacing the
// first one's clips without touching anything else in DIR.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "choreoseg/batch_csv.h"
#include "choreoseg/motion/bvh_reader.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace choreoseg::test;

namespace {


std::vector<std::string> sample_args(const fs::path& clips, const std::string& bpm = "120") {
    return {"segment", (sample_dir() / "dance.bvh").string(), "--bpm", bpm, "--first-beat", "1", "--offset", "0.25",
            "--clips", clips.string()};
}

std::vector<choreoseg::cli::batch::CsvRecord> index_of(const fs::path& dir) {
    return choreoseg::cli::batch::parse_csv(read_file(dir / "clips.csv"), "clips.csv");
}

}  // namespace

TEST(SegmentClips, IndexListsEveryClipWithItsSegment) {
    TempDir tmp;
    const auto r = run_cli(sample_args(tmp / "clips"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto result = nlohmann::json::parse(r.out);
    const auto rows = index_of(tmp / "clips");
    ASSERT_EQ(rows.size(), result["segments"].size() + 1);
    EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"clip", "segment", "start_s", "end_s", "start_frame",
                                                        "end_frame", "beats", "sources"}));
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto& f = rows[i].fields;
        const auto& seg = result["segments"][i - 1];
        ASSERT_TRUE(fs::exists(tmp / "clips" / f[0])) << f[0];
        EXPECT_EQ(f[0].rfind("dance_", 0), 0u) << f[0];
        EXPECT_EQ(f[1], std::to_string(i - 1));
        EXPECT_EQ(std::stoul(f[4]), seg["start_frame"].get<std::size_t>());
        EXPECT_EQ(std::stoul(f[5]), seg["end_frame"].get<std::size_t>());
        EXPECT_NEAR(std::stod(f[2]), seg["start_s"].get<double>(), 1e-4);
        const auto clip = choreoseg::motion::parse_bvh(read_file(tmp / "clips" / f[0]), f[0]);
        EXPECT_EQ(static_cast<std::size_t>(clip.frames.rows()), std::stoul(f[5]) - std::stoul(f[4]) + 1);
    }
    // The sample's first segment starts with the take; the second at a boundary with its cues.
    EXPECT_FALSE(rows[2].fields[7].empty()) << "a segment starting at a boundary names its cues";
}

TEST(SegmentClips, ASecondRunRemovesOnlyTheClipsTheOldIndexListed) {
    TempDir tmp;
    const fs::path dir = tmp / "clips";
    ASSERT_EQ(run_cli(sample_args(dir, "120")).exit_code, 0);
    std::set<std::string> first;
    for (std::size_t i = 1; i < index_of(dir).size(); ++i) first.insert(index_of(dir)[i].fields[0]);
    write_file(dir / "notes.txt", "mine");
    write_file(dir / "dance_999_0.bvh", "not listed in any index");

    // Another tempo: other beats, so other names for some clips.
    ASSERT_EQ(run_cli(sample_args(dir, "90")).exit_code, 0);
    std::set<std::string> second;
    for (std::size_t i = 1; i < index_of(dir).size(); ++i) second.insert(index_of(dir)[i].fields[0]);
    ASSERT_NE(first, second) << "the test needs runs that name their clips differently";
    for (const auto& name : first)
        EXPECT_EQ(fs::exists(dir / name), second.count(name) > 0) << name;
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));
    EXPECT_TRUE(fs::exists(dir / "dance_999_0.bvh")) << "not listed in the replaced index, so not ours to remove";
}

TEST(SegmentClips, DanceWithMelodyTakesGiveJsonClipsInTheirSchema) {
    CHOREOSEG_REQUIRE_SHARED_DATA(take, "dance_with_melody/DANCE_W_1/skeletons.json");
    TempDir tmp;
    const auto r = run_cli({"segment", take.string(), "--bpm", "120", "--first-beat", "0", "--clips",
                            (tmp / "clips").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = index_of(tmp / "clips");
    ASSERT_GT(rows.size(), 2u);
    const auto& first = rows[1].fields;
    EXPECT_EQ(first[0].rfind("DANCE_W_1_000_", 0), 0u) << first[0];
    const auto clip = nlohmann::json::parse(read_file(tmp / "clips" / first[0]));
    const std::size_t frames = std::stoul(first[5]) - std::stoul(first[4]) + 1;
    EXPECT_EQ(clip["skeletons"].size(), frames);
    EXPECT_EQ(clip["center"].size(), frames);
    // The clip reads back as a take of that length.
    const auto back = run_cli({"inspect", (tmp / "clips" / first[0]).string(), "--format", "json"});
    ASSERT_EQ(back.exit_code, 0) << back.err;
    EXPECT_EQ(nlohmann::json::parse(back.out)["frames"].get<std::size_t>(), frames);
}

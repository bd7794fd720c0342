// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg batch` as a user runs it: statuses, exit codes, output files, messages.
#include <gtest/gtest.h>

#include "batch_fixture.h"

using namespace choreoseg::test;
namespace fs = std::filesystem;

TEST(BatchE2E, BeatsOnlyManifestGivesStatusesAndExitOne) {
    TempDir tmp;
    const auto set = make_click_set(tmp.path(), 1, true);
    const auto r = run_cli({"batch", set.manifest.string(), "--beats-only", "--out", (tmp / "out").string(), "-j", "2"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(r.out.empty());
    const auto s = load_json(tmp / "out" / "summary.json");
    ASSERT_EQ(s["items"].size(), set.items);
    std::map<std::string, nlohmann::json> by_id;
    for (const auto& item : s["items"]) by_id[item["id"]] = item;
    for (int bpm : {96, 120, 150}) {
        const auto& item = by_id["song" + std::to_string(bpm) + "_0"];
        EXPECT_EQ(item["status"], "ok") << item;
        EXPECT_NEAR(item["tempo_bpm"].get<double>(), bpm, bpm * 0.02) << item;
        EXPECT_EQ(item["bpm_relation"], "same");
        const auto beats = load_json(tmp / "out" / (item["id"].get<std::string>() + ".beats.json"));
        EXPECT_FALSE(beats["beats"].empty());
        EXPECT_EQ(beats["check_bpm"]["agrees"], true);
    }
    EXPECT_EQ(by_id["corrupt"]["status"], "failed");
    EXPECT_NE(by_id["corrupt"]["error"].get<std::string>().find("corrupt.wav"), std::string::npos);
    EXPECT_EQ(by_id["missing"]["status"], "failed");
    EXPECT_NE(by_id["missing"]["error"].get<std::string>().find("no-such-song.wav"), std::string::npos);
    EXPECT_EQ(by_id["wrong_bpm"]["status"], "bpm_mismatch");
    EXPECT_FALSE(fs::exists(tmp / "out" / "corrupt.beats.json"));
    EXPECT_TRUE(fs::exists(tmp / "out" / "wrong_bpm.beats.json")) << "a disagreeing grid is still a result";
    EXPECT_EQ(read_file(tmp / "out" / "summary.csv").rfind("id,status,", 0), 0u);
    // Not a terminal: plain lines, no carriage returns; each failure on its own line.
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("choreoseg batch: corrupt: failed: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("choreoseg batch: 6/6 done, 2 failed"), std::string::npos) << r.err;
}

TEST(BatchE2E, OnlyBpmMismatchesExitThreeAndAllGoodExitsZero) {
    TempDir tmp;
    make_click_set(tmp.path(), 1, false);
    write_file(tmp / "mismatch.csv", "id,audio,check_bpm\na,songs/click120.wav,120\nb,songs/click150.wav,100\n");
    EXPECT_EQ(run_cli({"batch", (tmp / "mismatch.csv").string(), "--beats-only", "--out", (tmp / "o1").string()})
                  .exit_code,
              3);
    const auto ok = run_cli(
        {"batch", (tmp / "manifest.csv").string(), "--beats-only", "--out", (tmp / "o2").string(), "--quiet"});
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_EQ(ok.err, "") << "--quiet";
}

TEST(BatchE2E, DirectoryInputUsesStemsAsIds) {
    TempDir tmp;
    fs::create_directories(tmp / "lib" / "disc2");
    write_click_wav(tmp / "lib" / "alpha.wav", 120, 5);
    write_click_wav(tmp / "lib" / "disc2" / "beta.wav", 96, 5);
    const auto flat = run_cli({"batch", (tmp / "lib").string(), "--beats-only", "--out", (tmp / "flat").string()});
    EXPECT_EQ(flat.exit_code, 0) << flat.err;
    EXPECT_EQ(load_json(tmp / "flat" / "summary.json")["items"].size(), 1u);
    const auto deep = run_cli(
        {"batch", (tmp / "lib").string(), "--beats-only", "--recursive", "--out", (tmp / "deep").string()});
    EXPECT_EQ(deep.exit_code, 0) << deep.err;
    const auto s = load_json(tmp / "deep" / "summary.json");
    ASSERT_EQ(s["items"].size(), 2u);
    EXPECT_EQ(s["items"][0]["id"], "alpha");
    EXPECT_EQ(s["items"][1]["id"], "disc2.beta");
    EXPECT_TRUE(fs::exists(tmp / "deep" / "disc2.beta.beats.json"));
}

TEST(BatchE2E, BadManifestIsOneLineNamingFileAndLine) {
    TempDir tmp;
    write_file(tmp / "m.csv", "id,audio,tempo\na,a.wav,120\n");
    const auto r = run_cli({"batch", (tmp / "m.csv").string(), "--beats-only", "--out", (tmp / "out").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("choreoseg batch: " + (tmp / "m.csv").string() + ":1: unknown column \"tempo\"", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(BatchE2E, UsageErrorsExitTwo) {
    TempDir tmp;
    write_file(tmp / "m.csv", "id,audio\n");
    EXPECT_EQ(run_cli({"batch", (tmp / "m.csv").string(), "--beats-only"}).exit_code, 2) << "--out is required";
    EXPECT_EQ(run_cli({"batch", (tmp / "m.csv").string(), "--beats-only", "--out", (tmp / "o").string(), "--shard",
                       "0/2"})
                  .exit_code,
              2);
    EXPECT_EQ(run_cli({"batch", (tmp / "m.csv").string(), "--out", (tmp / "o").string(), "--jobs", "0"}).exit_code, 2);
    EXPECT_EQ(run_cli({"batch", "--out", (tmp / "o").string()}).exit_code, 2) << "neither input nor --merge";
}

TEST(BatchE2E, MergeOfADirectoryWithoutSummariesFails) {
    TempDir tmp;
    fs::create_directories(tmp / "empty");
    const auto r = run_cli({"batch", "--merge", (tmp / "empty").string(), "--out", (tmp / "m").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find((tmp / "empty").string()), std::string::npos) << r.err;
}

TEST(BatchE2E, FailFastStopsAtTheFirstFailure) {
    TempDir tmp;
    make_click_set(tmp.path(), 1, false);
    write_file(tmp / "ff.csv", "id,audio\nbad,songs/none.wav\na,songs/click120.wav\nb,songs/click96.wav\n");
    const auto r =
        run_cli({"batch", (tmp / "ff.csv").string(), "--beats-only", "--fail-fast", "-j", "1", "--out", (tmp / "o").string()});
    EXPECT_EQ(r.exit_code, 1);
    const auto s = load_json(tmp / "o" / "summary.json");
    EXPECT_EQ(s["items"][0]["status"], "failed");
    EXPECT_EQ(s["items"][1]["status"], "skipped");
    EXPECT_EQ(s["items"][2]["status"], "skipped");
    EXPECT_EQ(s["run"]["stopped"], "fail_fast");
}

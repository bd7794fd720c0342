// SPDX-License-Identifier: GPL-3.0-or-later
// The batch command after flag parsing, in-process with a fake ItemKind.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <sstream>

#include "batch_fake_kind.h"
#include "choreoseg/batch_cli.h"
#include "choreoseg/cli_common.h"
#include "support/test_support.h"

using namespace choreoseg::cli::batch;
using choreoseg::cli::InputError;
using choreoseg::test::FakeKind;
using choreoseg::test::read_file;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;
namespace fs = std::filesystem;

namespace {
KindFactory fake_factory(FakeKind& fake) {
    return [&fake](BatchMode) { return std::optional<ItemKind>(fake.kind()); };
}
}  // namespace

TEST(BatchCli, RunsADirectoryAndNamesItemsByStem) {
    TempDir tmp;
    for (const char* f : {"in/a.bvh", "in/a.wav", "in/b-fail.bvh", "in/b-fail.ogg", "in/c.bvh"}) {
        fs::create_directories((tmp / f).parent_path());
        write_file(tmp / f, "x");
    }
    FakeKind fake;
    BatchCliOptions o;
    o.input = (tmp / "in").string();
    o.out_dir = (tmp / "out").string();
    o.jobs = 2;
    std::ostringstream err;
    EXPECT_EQ(run_batch_cli(o, fake_factory(fake), err, ProgressStyle::Lines), 1);
    const auto j = nlohmann::json::parse(read_file(tmp / "out" / "summary.json"));
    ASSERT_EQ(j["items"].size(), 3u);
    EXPECT_EQ(j["kind"], "segments");
    EXPECT_EQ(j["items"][0]["id"], "a");
    EXPECT_EQ(j["items"][0]["status"], "ok");
    EXPECT_EQ(j["items"][1]["status"], "failed");
    EXPECT_EQ(j["items"][2]["id"], "c");
    EXPECT_EQ(j["items"][2]["error"], (tmp / "in" / "c.bvh").string() +
                                          ": no audio file with the same stem (.wav, .flac, .ogg, .mp3)");
    EXPECT_EQ(fake.calls.load(), 2);
    EXPECT_NE(err.str().find("choreoseg batch: 3 items: 1 ok, 2 failed, 0 skipped, 0 bpm_mismatch"), std::string::npos)
        << err.str();
}

TEST(BatchCli, ManifestShardsAndMergeThroughTheCommand) {
    TempDir tmp;
    std::string manifest = "id,audio,check_bpm\n";
    for (int i = 0; i < 9; ++i) manifest += std::string("s").append(std::to_string(i)) + (i == 4 ? "-mismatch" : "") + ",s.wav,100\n";
    write_file(tmp / "m.csv", manifest);
    FakeKind fake;
    std::ostringstream err;
    for (const char* shard : {"1/3", "2/3", "3/3"}) {
        BatchCliOptions o;
        o.input = (tmp / "m.csv").string();
        o.out_dir = (tmp / "out").string();
        o.beats_only = true;
        o.shard = shard;
        o.quiet = true;
        const int code = run_batch_cli(o, fake_factory(fake), err);
        EXPECT_EQ(code, std::string(shard) == "2/3" ? 3 : 0) << shard;  // s4 is in shard 2
    }
    EXPECT_EQ(err.str(), "") << "--quiet";
    BatchCliOptions m;
    m.merge = {(tmp / "out").string()};
    m.out_dir = (tmp / "out").string();
    EXPECT_EQ(run_batch_cli(m, fake_factory(fake), err), 3);
    const auto j = nlohmann::json::parse(read_file(tmp / "out" / "summary.json"));
    EXPECT_EQ(j["kind"], "beats");
    ASSERT_EQ(j["items"].size(), 9u);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(j["items"][i]["index"], i);
    EXPECT_EQ(j["aggregate"]["bpm_mismatch"], 1);
    EXPECT_EQ(j["aggregate"]["bpm_checked"], 9);
}

TEST(BatchCli, BadFlagCombinationsAreUsageErrors) {
    FakeKind fake;
    std::ostringstream err;
    BatchCliOptions o;
    o.input = "x.csv";
    EXPECT_THROW(run_batch_cli(o, fake_factory(fake), err), CLI::ValidationError) << "--out missing";
    o.out_dir = "out";
    o.merge = {"a"};
    EXPECT_THROW(run_batch_cli(o, fake_factory(fake), err), CLI::ValidationError) << "--merge with an input";
    o.merge.clear();
    o.shard = "4/3";
    EXPECT_THROW(run_batch_cli(o, fake_factory(fake), err), CLI::ValidationError);
    BatchCliOptions none;
    none.out_dir = "out";
    EXPECT_THROW(run_batch_cli(none, fake_factory(fake), err), CLI::ValidationError) << "no input";
}

TEST(BatchCli, RecursiveOnAManifestIsAUsageError) {
    TempDir tmp;
    write_file(tmp / "m.csv", "id,mocap,audio\n");
    FakeKind fake;
    std::ostringstream err;
    BatchCliOptions o;
    o.input = (tmp / "m.csv").string();
    o.out_dir = (tmp / "out").string();
    o.recursive = true;
    EXPECT_THROW(run_batch_cli(o, fake_factory(fake), err), CLI::ValidationError);
}

TEST(BatchCli, BadManifestFailsBeforeAnyOutput) {
    TempDir tmp;
    write_file(tmp / "m.csv", "id,mocap,audio,tempo\n");
    FakeKind fake;
    std::ostringstream err;
    BatchCliOptions o;
    o.input = (tmp / "m.csv").string();
    o.out_dir = (tmp / "out").string();
    EXPECT_THROW(run_batch_cli(o, fake_factory(fake), err), InputError);
    EXPECT_FALSE(fs::exists(tmp / "out")) << "no half-made output for bad input";
}

TEST(BatchCli, MissingAnalysisSaysNotBuiltYet) {
    BatchCliOptions o;
    o.input = "m.csv";
    o.out_dir = "out";
    std::ostringstream err;
    EXPECT_EQ(run_batch_cli(o, [](BatchMode) { return std::optional<ItemKind>(); }, err), 1);
}

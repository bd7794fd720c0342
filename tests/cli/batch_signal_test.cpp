// SPDX-License-Identifier: GPL-3.0-or-later
// Stopping a batch: SIGTERM finishes the items in flight and writes the summary; a run
// killed outright (SIGKILL) and then resumed ends with the summary of an uninterrupted run.
#include <gtest/gtest.h>

#include "batch_fixture.h"

using namespace choreoseg::test;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> batch_args(const BatchSet& set, const fs::path& out) {
    return {choreoseg_binary(), "batch", set.manifest.string(), "--beats-only", "--out", out.string(), "-j", "1"};
}
}  // namespace

TEST(BatchSignals, SigtermFinishesInFlightWritesSummaryAndExitsNonZero) {
    TempDir tmp;
    const auto set = make_click_set(tmp.path(), 12, false);  // 36 items
    fs::create_directories(tmp / "out");
    Process p(batch_args(set, tmp / "out"), tmp.path());
    ASSERT_TRUE(wait_for_files(tmp / "out", ".beats.json", 2, std::chrono::seconds(60))) << read_file(tmp / "stderr");
    p.signal(SIGTERM);
    const int code = p.wait();
    EXPECT_EQ(code, 128 + SIGTERM) << read_file(tmp / "stderr");
    const auto s = load_json(tmp / "out" / "summary.json");
    EXPECT_EQ(s["run"]["stopped"], "interrupted");
    EXPECT_EQ(s["items"].size(), set.items);
    const std::size_t ok = s["aggregate"]["ok"].get<std::size_t>();
    const std::size_t skipped = s["aggregate"]["skipped"].get<std::size_t>();
    EXPECT_GE(ok, 2u);
    EXPECT_GT(skipped, 0u) << "the batch ended before the signal could stop it";
    EXPECT_EQ(ok + skipped, set.items) << "nothing failed: items in flight finished";
    std::size_t results = 0;
    for (const auto& e : fs::directory_iterator(tmp / "out")) {
        const std::string name = e.path().filename().string();
        EXPECT_NE(name.front(), '.') << "temporary left behind: " << name;
        if (name.size() > 11 && name.substr(name.size() - 11) == ".beats.json") ++results;
    }
    EXPECT_EQ(results, ok) << "every ok row has its result file and no other exists";
    EXPECT_TRUE(fs::exists(tmp / "out" / "summary.csv"));
    EXPECT_NE(read_file(tmp / "stderr").find("stopping after the items in flight"), std::string::npos);
}

TEST(BatchSignals, KilledRunResumedGivesTheUninterruptedSummary) {
    TempDir tmp;
    const auto set = make_click_set(tmp.path(), 4, true);  // 15 items, 2 fail, 1 mismatch
    fs::create_directories(tmp / "logs");
    EXPECT_EQ(run_to_end(batch_args(set, tmp / "whole"), tmp / "logs"), 1);

    fs::create_directories(tmp / "resumed");
    {
        Process p(batch_args(set, tmp / "resumed"), tmp / "logs");
        ASSERT_TRUE(wait_for_files(tmp / "resumed", ".beats.json", 3, std::chrono::seconds(60)));
        p.signal(SIGKILL);
        EXPECT_EQ(p.wait(), 128 + SIGKILL);
    }
    EXPECT_FALSE(fs::exists(tmp / "resumed" / "summary.json")) << "killed before the end";
    auto args = batch_args(set, tmp / "resumed");
    args.push_back("--resume");
    EXPECT_EQ(run_to_end(args, tmp / "logs"), 1);
    const auto whole = load_json(tmp / "whole" / "summary.json");
    const auto resumed = load_json(tmp / "resumed" / "summary.json");
    EXPECT_GE(resumed["run"]["resumed"].get<int>(), 3);
    EXPECT_EQ(comparable_items(resumed), comparable_items(whole));
    EXPECT_EQ(resumed["aggregate"], whole["aggregate"]);
}

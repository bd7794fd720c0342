// SPDX-License-Identifier: GPL-3.0-or-later
// The documented GNU parallel form (docs/batch.md): three shards side by side into one
// output directory, then --merge; the union must equal the unsharded run item for item.
#include <gtest/gtest.h>

#include "batch_fixture.h"

using namespace choreoseg::test;
namespace fs = std::filesystem;

TEST(BatchParallel, GnuParallelShardsThenMergeEqualTheUnshardedRun) {
    if (!on_path("parallel")) GTEST_SKIP() << "GNU parallel not installed (Debian package `parallel`)";
    TempDir tmp;
    const auto set = make_click_set(tmp.path(), 2, true);  // 9 items
    fs::create_directories(tmp / "logs");
    EXPECT_EQ(run_to_end({choreoseg_binary(), "batch", set.manifest.string(), "--beats-only", "--out",
                          (tmp / "whole").string(), "-j", "1", "-q"},
                         tmp / "logs"),
              1);

    // parallel -j3 choreoseg batch MANIFEST --beats-only --out OUT -j1 -q --shard {}/3 ::: 1 2 3
    const int code = run_to_end({"parallel", "--will-cite", "-j3", choreoseg_binary(), "batch", set.manifest.string(),
                                 "--beats-only", "--out", (tmp / "sharded").string(), "-j", "1", "-q",
                                 "--shard", "{}/3", ":::", "1", "2", "3"},
                                tmp / "logs");
    // GNU parallel exits with the number of jobs that failed: shard 1 holds the corrupt file,
    // shard 2 the missing one, shard 3 the wrong manual BPM (round-robin over 9 rows).
    EXPECT_EQ(code, 3) << read_file(tmp / "logs" / "stderr");
    for (int k = 1; k <= 3; ++k)
        EXPECT_TRUE(fs::exists(tmp / "sharded" / ("summary.shard-" + std::to_string(k) + "-of-3.json"))) << k;

    const auto merged = run_cli({"batch", "--merge", (tmp / "sharded").string(), "--out", (tmp / "sharded").string()});
    EXPECT_EQ(merged.exit_code, 1) << merged.err;
    const auto whole = load_json(tmp / "whole" / "summary.json");
    const auto joined = load_json(tmp / "sharded" / "summary.json");
    EXPECT_EQ(comparable_items(joined), comparable_items(whole));
    EXPECT_EQ(joined["aggregate"], whole["aggregate"]);
    for (const auto& item : whole["items"]) {
        if (item["result"].is_null()) continue;
        const std::string name = item["result"];
        EXPECT_EQ(read_file(tmp / "sharded" / name), read_file(tmp / "whole" / name)) << name;
    }
}

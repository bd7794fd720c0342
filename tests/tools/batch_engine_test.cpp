// SPDX-License-Identifier: GPL-3.0-or-later
// The engine end to end with a fake ItemKind: statuses, result files, summaries, exit
// codes, resume, shards and merge.
#include <gtest/gtest.h>

#include <filesystem>

#include "batch_fake_kind.h"
#include "choreoseg/batch_engine.h"
#include "choreoseg/batch_merge.h"
#include "choreoseg/cli_common.h"
#include "support/test_support.h"

using namespace choreoseg::cli::batch;
using choreoseg::cli::InputError;
using choreoseg::test::FakeKind;
using choreoseg::test::read_file;
using choreoseg::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::vector<BatchItem> mixed_items(std::size_t n) {
    std::vector<BatchItem> v;
    for (std::size_t i = 0; i < n; ++i) {
        BatchItem it;
        it.index = i;
        it.id = std::string("item").append(std::to_string(i));
        if (i % 10 == 3) it.id += "-fail";
        if (i % 10 == 7) it.id += "-mismatch";
        if (i % 10 == 7) it.check_bpm = 100.0;
        if (i % 4 == 0) it.truth = "truth.json";
        it.bpm = 90.0 + static_cast<double>(i);
        it.audio = it.id + ".wav";
        v.push_back(it);
    }
    return v;
}

BatchConfig config_for(const fs::path& out, std::size_t input_items) {
    BatchConfig c;
    c.kind_name = "fake";
    c.out_dir = out.string();
    c.jobs = 2;
    c.input_items = input_items;
    return c;
}

nlohmann::json load_json(const fs::path& p) { return nlohmann::json::parse(read_file(p)); }

// The per-item part of a summary, without what legitimately differs between two runs of
// the same input (time taken).
nlohmann::json comparable_items(const nlohmann::json& summary) {
    nlohmann::json items = summary.at("items");
    for (auto& item : items) item.erase("seconds");
    return items;
}

}  // namespace

TEST(BatchEngine, StatusesResultFilesAndSummaries) {
    TempDir tmp;
    FakeKind fake;
    const auto items = mixed_items(10);
    const fs::path out = tmp / "out";
    const Summary s = run_batch(items, fake.kind(), config_for(out, items.size()));
    ASSERT_EQ(s.rows.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        const auto& row = s.rows[i];
        EXPECT_EQ(row.index, i);
        const ItemStatus expected = i == 3 ? ItemStatus::Failed : i == 7 ? ItemStatus::BpmMismatch : ItemStatus::Ok;
        EXPECT_EQ(row.result.status, expected) << row.id;
        const fs::path result = out / (items[i].id + ".fake.json");
        EXPECT_EQ(fs::exists(result), expected != ItemStatus::Failed) << row.id;
        EXPECT_TRUE(row.result.seconds.has_value());
    }
    EXPECT_EQ(s.rows[3].result.error, "item3-fail.wav: corrupt file");
    EXPECT_EQ(exit_code(s), 1);

    const auto j = load_json(out / "summary.json");
    EXPECT_EQ(j["items"].size(), 10u);
    EXPECT_EQ(j["items"][3]["status"], "failed");
    EXPECT_EQ(j["items"][7]["status"], "bpm_mismatch");
    EXPECT_EQ(j["items"][7]["bpm_relation"], "double");
    EXPECT_EQ(j["items"][0]["result"], "item0.fake.json");
    EXPECT_DOUBLE_EQ(j["items"][5]["tempo_bpm"].get<double>(), 95.0);
    EXPECT_EQ(j["aggregate"]["with_truth"], 3);  // items 0, 4, 8
    EXPECT_EQ(j["aggregate"]["failed"], 1);
    EXPECT_EQ(read_file(out / "summary.csv").rfind("id,status,", 0), 0u);
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left behind: " << e.path();
}

TEST(BatchEngine, OnlyBpmMismatchesExitThree) {
    TempDir tmp;
    FakeKind fake;
    auto without = [](std::vector<BatchItem> items, const std::string& word) {
        std::erase_if(items, [&](const BatchItem& i) { return i.id.find(word) != std::string::npos; });
        return items;
    };
    const auto no_failures = without(mixed_items(10), "fail");
    EXPECT_EQ(exit_code(run_batch(no_failures, fake.kind(), config_for(tmp / "a", 10))), 3);
    const auto clean = without(no_failures, "mismatch");
    EXPECT_EQ(exit_code(run_batch(clean, fake.kind(), config_for(tmp / "b", 10))), 0);
}

TEST(BatchEngine, ListingErrorsFailWithoutCallingTheRunner) {
    TempDir tmp;
    FakeKind fake;
    std::vector<BatchItem> items = mixed_items(2);
    items[1].listing_error = "x.bvh: no audio file with the same stem";
    const Summary s = run_batch(items, fake.kind(), config_for(tmp / "out", 2));
    EXPECT_EQ(fake.calls.load(), 1);
    EXPECT_EQ(s.rows[1].result.status, ItemStatus::Failed);
    EXPECT_EQ(s.rows[1].result.error, "x.bvh: no audio file with the same stem");
}

TEST(BatchEngine, FailFastStopsAfterTheFirstFailure) {
    TempDir tmp;
    FakeKind fake;
    auto items = mixed_items(30);
    BatchConfig c = config_for(tmp / "out", items.size());
    c.jobs = 1;
    c.fail_fast = true;
    const Summary s = run_batch(items, fake.kind(), c);
    EXPECT_EQ(fake.calls.load(), 4);  // items 0..3, item 3 fails
    EXPECT_EQ(s.stopped, StopReason::FailFast);
    EXPECT_EQ(s.rows[29].result.status, ItemStatus::Skipped);
    EXPECT_EQ(exit_code(s), 1);
    EXPECT_EQ(load_json(tmp / "out" / "summary.json")["run"]["stopped"], "fail_fast");
}

TEST(BatchEngine, ResumeAfterAnInterruptedRunGivesTheUninterruptedSummary) {
    TempDir tmp;
    const auto items = mixed_items(40);

    FakeKind whole;
    run_batch(items, whole.kind(), config_for(tmp / "whole", items.size()));

    // First attempt is interrupted after some items (as by SIGTERM).
    std::atomic<bool> interrupt{false};
    FakeKind first;
    first.work_time = std::chrono::milliseconds(25);  // slow enough for the pool to notice mid-run
    ItemKind stopping = first.kind();
    const ItemRunner inner = stopping.run;
    stopping.run = [&](const BatchItem& item, const std::atomic<bool>& stop) {
        if (item.index == 12) interrupt.store(true);
        return inner(item, stop);
    };
    BatchConfig c = config_for(tmp / "resumed", items.size());
    c.interrupt = &interrupt;
    const Summary partial = run_batch(items, stopping, c);
    EXPECT_EQ(partial.stopped, StopReason::Interrupted);
    const auto partial_json = load_json(tmp / "resumed" / "summary.json");
    EXPECT_GT(partial_json["aggregate"]["skipped"].get<int>(), 0) << "the interrupt came too late to test resume";
    EXPECT_EQ(partial_json["run"]["stopped"], "interrupted");

    // A killed writer may also leave a temporary and a truncated result; resume must cope.
    choreoseg::test::write_file(tmp / "resumed" / ".item1.fake.json.tmp.AbC123", "{\"id\":");
    choreoseg::test::write_file(tmp / "resumed" / "item2.fake.json", "{\"id\": \"item2\", \"tempo\"");

    FakeKind second;
    BatchConfig again = config_for(tmp / "resumed", items.size());
    again.resume = true;
    const Summary resumed = run_batch(items, second.kind(), again);
    EXPECT_EQ(exit_code(resumed), 1);  // item3 fails in both runs
    EXPECT_GT(resumed.resumed, 0u);
    EXPECT_LT(second.calls.load(), 40) << "complete results must not be recomputed";
    EXPECT_FALSE(fs::exists(tmp / "resumed" / ".item1.fake.json.tmp.AbC123"));
    EXPECT_EQ(comparable_items(load_json(tmp / "resumed" / "summary.json")),
              comparable_items(load_json(tmp / "whole" / "summary.json")));
    EXPECT_EQ(load_json(tmp / "resumed" / "summary.json")["aggregate"],
              load_json(tmp / "whole" / "summary.json")["aggregate"]);
    EXPECT_EQ(read_file(tmp / "resumed" / "item2.fake.json"), read_file(tmp / "whole" / "item2.fake.json"))
        << "a truncated result is recomputed";
}

TEST(BatchEngine, ResumeRecomputesResultsOfAnotherKindOrItem) {
    TempDir tmp;
    FakeKind fake;
    const auto items = mixed_items(3);
    fs::create_directories(tmp / "out");
    choreoseg::test::write_file(tmp / "out" / "item0.fake.json", "{\"id\": \"someone-else\"}");
    BatchConfig c = config_for(tmp / "out", 3);
    c.resume = true;
    const Summary s = run_batch(items, fake.kind(), c);
    EXPECT_EQ(s.resumed, 0u);
    EXPECT_EQ(fake.calls.load(), 3);
    EXPECT_EQ(load_json(tmp / "out" / "item0.fake.json")["id"], "item0");
}

TEST(BatchEngine, AFailureRemovesAStaleResultSoResumeCannotTrustIt) {
    TempDir tmp;
    FakeKind fake;
    auto items = mixed_items(4);
    fs::create_directories(tmp / "out");
    choreoseg::test::write_file(tmp / "out" / "item3-fail.fake.json",
                                "{\"id\":\"item3-fail\",\"status\":\"ok\",\"tempo\":1,\"segments\":1,\"scored\":false}");
    run_batch(items, fake.kind(), config_for(tmp / "out", 4));
    EXPECT_FALSE(fs::exists(tmp / "out" / "item3-fail.fake.json"));
}

TEST(BatchEngine, UnionOfShardsEqualsTheUnshardedRunItemForItem) {
    TempDir tmp;
    const auto items = mixed_items(25);
    FakeKind whole;
    run_batch(items, whole.kind(), config_for(tmp / "whole", items.size()));
    for (std::size_t k = 1; k <= 3; ++k) {
        FakeKind part;
        BatchConfig c = config_for(tmp / "shards", items.size());
        c.shard = ShardSpec{k, 3};
        run_batch(select_shard(items, c.shard), part.kind(), c);
    }
    EXPECT_TRUE(fs::exists(tmp / "shards" / "summary.shard-2-of-3.csv"));
    EXPECT_FALSE(fs::exists(tmp / "shards" / "summary.json"));

    nlohmann::json union_items = nlohmann::json::array();
    for (std::size_t k = 1; k <= 3; ++k) {
        const auto j = load_json(tmp / "shards" / ("summary.shard-" + std::to_string(k) + "-of-3.json"));
        EXPECT_EQ(j["input_items"], 25);
        for (const auto& item : j["items"]) union_items.push_back(item);
    }
    std::sort(union_items.begin(), union_items.end(),
              [](const nlohmann::json& a, const nlohmann::json& b) { return a["index"] < b["index"]; });
    for (auto& item : union_items) item.erase("seconds");
    EXPECT_EQ(union_items, comparable_items(load_json(tmp / "whole" / "summary.json")));
    for (const auto& item : items) {
        if (item.id.find("fail") != std::string::npos) continue;
        EXPECT_EQ(read_file(tmp / "shards" / (item.id + ".fake.json")),
                  read_file(tmp / "whole" / (item.id + ".fake.json")));
    }

    // --merge joins them into the unsharded summary.
    const Summary merged = merge_summaries({(tmp / "shards").string()}, (tmp / "shards").string());
    write_summary(merged, (tmp / "shards").string(), "summary");
    const auto m = load_json(tmp / "shards" / "summary.json");
    EXPECT_EQ(comparable_items(m), comparable_items(load_json(tmp / "whole" / "summary.json")));
    EXPECT_EQ(m["aggregate"], load_json(tmp / "whole" / "summary.json")["aggregate"]);
    EXPECT_EQ(exit_code(merged), 1);
}

TEST(BatchEngine, MergeRewritesResultPathsRelativeToTheOutput) {
    TempDir tmp;
    const auto items = mixed_items(4);
    for (std::size_t k = 1; k <= 2; ++k) {
        FakeKind part;
        BatchConfig c = config_for(tmp / ("node" + std::to_string(k)), items.size());
        c.shard = ShardSpec{k, 2};
        run_batch(select_shard(items, c.shard), part.kind(), c);
    }
    const Summary merged =
        merge_summaries({(tmp / "node1").string(), (tmp / "node2").string()}, (tmp / "all").string());
    ASSERT_EQ(merged.rows.size(), 4u);
    EXPECT_EQ(merged.rows[0].id, "item0");
    EXPECT_EQ(merged.rows[0].result_file, "../node1/item0.fake.json");
    EXPECT_EQ(merged.rows[1].result_file, "../node2/item1.fake.json");
}

TEST(BatchEngine, MergeRejectsMissingShardsDuplicatesAndMixedKinds) {
    TempDir tmp;
    const auto items = mixed_items(6);
    for (std::size_t k = 1; k <= 3; k += 2) {  // shards 1 and 3 only
        FakeKind part;
        BatchConfig c = config_for(tmp / "s", items.size());
        c.shard = ShardSpec{k, 3};
        run_batch(select_shard(items, c.shard), part.kind(), c);
    }
    try {
        merge_summaries({(tmp / "s").string()}, (tmp / "s").string());
        FAIL() << "a missing shard must be an error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--merge: shard 2/3 missing (read: 2 shard summaries)");
    }
    FakeKind a, b;
    run_batch(items, a.kind(), config_for(tmp / "x", items.size()));
    run_batch(items, b.kind(), config_for(tmp / "y", items.size()));
    EXPECT_THROW(merge_summaries({(tmp / "x").string(), (tmp / "y").string()}, (tmp / "m").string()), InputError)
        << "the same ids twice";
    FakeKind c;
    BatchConfig other = config_for(tmp / "z", 1);
    other.kind_name = "beats";
    run_batch({items[0]}, c.kind(), other);
    auto only_first = items;
    only_first.erase(only_first.begin());
    FakeKind d;
    run_batch(only_first, d.kind(), config_for(tmp / "w", only_first.size()));
    EXPECT_THROW(merge_summaries({(tmp / "z").string(), (tmp / "w").string()}, (tmp / "m").string()), InputError)
        << "beats and fake summaries do not mix";
    EXPECT_THROW(merge_summaries({(tmp / "empty-dir-that-does-not-exist").string()}, (tmp / "m").string()),
                 InputError);
}

TEST(BatchEngine, UnusableOutputDirectoryIsAnInputError) {
    TempDir tmp;
    choreoseg::test::write_file(tmp / "file", "x");
    FakeKind fake;
    EXPECT_THROW(run_batch(mixed_items(1), fake.kind(), config_for(tmp / "file" / "sub", 1)), InputError);
}

TEST(BatchEngine, ResumeRerunsAnItemWhoseParametersChanged) {
    TempDir tmp;
    const auto items = mixed_items(3);
    FakeKind first;
    ItemKind k8 = first.kind();
    k8.parameters = {{"min_segment_beats", 8.0}};
    run_batch(items, k8, config_for(tmp / "out", 3));
    EXPECT_EQ(load_json(tmp / "out" / "item0.fake.json")["provenance"]["parameters"]["min_segment_beats"], 8.0);

    FakeKind second;
    ItemKind k2 = second.kind();
    k2.parameters = {{"min_segment_beats", 2.0}};
    BatchConfig c = config_for(tmp / "out", 3);
    c.resume = true;
    const Summary s = run_batch(items, k2, c);
    EXPECT_EQ(s.resumed, 0u);
    EXPECT_EQ(second.calls.load(), 3);
    EXPECT_EQ(s.rerun, 3u);
    const auto summary = load_json(tmp / "out" / "summary.json");
    EXPECT_EQ(summary["items"][0]["note"], "rerun: parameters changed");
    EXPECT_EQ(summary["run"]["rerun"], 3);
    EXPECT_NE(read_file(tmp / "out" / "summary.csv").find(",rerun: parameters changed\n"), std::string::npos);
    EXPECT_EQ(load_json(tmp / "out" / "item0.fake.json")["provenance"]["parameters"]["min_segment_beats"], 2.0);

    // Same settings again: everything complete is recalled, nothing noted.
    FakeKind third;
    ItemKind again = third.kind();
    again.parameters = k2.parameters;
    const Summary s3 = run_batch(items, again, c);
    EXPECT_EQ(s3.resumed, 3u);
    EXPECT_EQ(s3.rerun, 0u);
    EXPECT_TRUE(load_json(tmp / "out" / "summary.json")["items"][0]["note"].is_null());
}

TEST(BatchEngine, ResumeRerunsAnItemWhoseColumnsOrFilesChanged) {
    TempDir tmp;
    auto items = mixed_items(2);
    choreoseg::test::write_file(tmp / "a.bvh", "first take");
    items[0].mocap = (tmp / "a.bvh").string();
    FakeKind first;
    run_batch(items, first.kind(), config_for(tmp / "out", 2));

    choreoseg::test::write_file(tmp / "a.bvh", "a longer, edited take");
    items[1].offset_s = 1.5;
    FakeKind second;
    BatchConfig c = config_for(tmp / "out", 2);
    c.resume = true;
    const Summary s = run_batch(items, second.kind(), c);
    EXPECT_EQ(second.calls.load(), 2);
    const auto summary = load_json(tmp / "out" / "summary.json");
    EXPECT_EQ(summary["items"][0]["note"], "rerun: inputs changed");
    EXPECT_EQ(summary["items"][1]["note"], "rerun: parameters changed");
}

TEST(BatchEngine, ResumeRerunsAResultWithoutProvenance) {
    TempDir tmp;
    const auto items = mixed_items(1);
    fs::create_directories(tmp / "out");
    choreoseg::test::write_file(tmp / "out" / "item0.fake.json",
                                "{\"id\":\"item0\",\"status\":\"ok\",\"tempo\":1,\"segments\":1,\"scored\":true}");
    FakeKind fake;
    BatchConfig c = config_for(tmp / "out", 1);
    c.resume = true;
    const Summary s = run_batch(items, fake.kind(), c);
    EXPECT_EQ(fake.calls.load(), 1);
    EXPECT_EQ(s.rows[0].note, "rerun: no provenance recorded");
}

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <thread>

#include "batch_fake_kind.h"
#include "choreoseg/batch_pool.h"

using namespace choreoseg::cli::batch;
using choreoseg::test::FakeKind;

namespace {
std::vector<BatchItem> items(const std::vector<std::string>& ids) {
    std::vector<BatchItem> v;
    for (const auto& id : ids) {
        BatchItem it;
        it.index = v.size();
        it.id = id;
        it.audio = id + ".wav";
        v.push_back(it);
    }
    return v;
}
}  // namespace

TEST(BatchPool, RunsEveryItemOnceAndKeepsInputOrder) {
    FakeKind fake;
    const auto list = items({"a", "b-fail", "c", "d-mismatch", "e"});
    PoolOptions opt;
    opt.jobs = 3;
    std::vector<std::string> done;
    const auto out = run_pool(list, opt, fake.kind().run,
                              [&](const BatchItem& item, const ItemResult&) { done.push_back(item.id); });
    EXPECT_EQ(fake.calls.load(), 5);
    EXPECT_EQ(done.size(), 5u);
    ASSERT_EQ(out.results.size(), 5u);
    EXPECT_EQ(out.results[0].status, ItemStatus::Ok);
    EXPECT_EQ(out.results[1].status, ItemStatus::Failed);
    EXPECT_EQ(out.results[1].error, "b-fail.wav: corrupt file") << "the exception becomes the item's error";
    EXPECT_EQ(out.results[2].status, ItemStatus::Ok);
    EXPECT_EQ(out.results[3].status, ItemStatus::BpmMismatch);
    EXPECT_EQ(out.results[4].status, ItemStatus::Ok);
    EXPECT_EQ(out.stopped, StopReason::None);
}

TEST(BatchPool, NeverRunsMoreItemsAtOnceThanJobs) {
    FakeKind fake;
    fake.work_time = std::chrono::milliseconds(5);
    std::vector<std::string> ids;
    for (int i = 0; i < 24; ++i) ids.push_back(std::string("i").append(std::to_string(i)));
    PoolOptions opt;
    opt.jobs = 3;
    run_pool(items(ids), opt, fake.kind().run);
    EXPECT_EQ(fake.calls.load(), 24);
    EXPECT_LE(fake.max_in_flight.load(), 3);
    EXPECT_GE(fake.max_in_flight.load(), 2) << "items should overlap with 3 jobs";
}

TEST(BatchPool, FailFastSkipsWhatWasNotStarted) {
    FakeKind fake;
    std::vector<std::string> ids{"first-fail"};
    for (int i = 0; i < 10; ++i) ids.push_back(std::string("i").append(std::to_string(i)));
    PoolOptions opt;
    opt.jobs = 1;
    opt.fail_fast = true;
    const auto out = run_pool(items(ids), opt, fake.kind().run);
    EXPECT_EQ(fake.calls.load(), 1);
    EXPECT_EQ(out.stopped, StopReason::FailFast);
    EXPECT_EQ(out.results[0].status, ItemStatus::Failed);
    for (std::size_t i = 1; i < out.results.size(); ++i) {
        EXPECT_EQ(out.results[i].status, ItemStatus::Skipped);
        EXPECT_EQ(out.results[i].error, "not run: --fail-fast stopped the batch");
    }
}

TEST(BatchPool, InterruptLetsItemsInFlightFinishAndSkipsTheRest) {
    std::atomic<bool> interrupt{false};
    std::atomic<int> started{0};
    ItemRunner slow = [&](const BatchItem&, const std::atomic<bool>&) {
        if (++started == 2) interrupt.store(true);  // the "signal" arrives during item 2
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        ItemResult r;
        r.status = ItemStatus::Ok;
        return r;
    };
    std::vector<std::string> ids;
    for (int i = 0; i < 40; ++i) ids.push_back(std::string("i").append(std::to_string(i)));
    PoolOptions opt;
    opt.jobs = 2;
    opt.interrupt = &interrupt;
    opt.tick_s = 0.005;
    const auto out = run_pool(items(ids), opt, slow);
    EXPECT_EQ(out.stopped, StopReason::Interrupted);
    std::size_t ok = 0, skipped = 0;
    for (const auto& r : out.results) {
        if (r.status == ItemStatus::Ok) ++ok;
        if (r.status == ItemStatus::Skipped) {
            ++skipped;
            EXPECT_EQ(r.error, "not run: the batch was interrupted");
        }
    }
    EXPECT_EQ(ok, static_cast<std::size_t>(started.load())) << "every started item finished";
    EXPECT_GE(ok, 2u);
    EXPECT_LE(ok, 6u) << "the pool should stop within a few items of the interrupt";
    EXPECT_EQ(ok + skipped, 40u);
}

TEST(BatchPool, NonStandardExceptionsFailTheItemOnly) {
    ItemRunner bad = [](const BatchItem& item, const std::atomic<bool>&) -> ItemResult {
        if (item.id == "b") throw 42;
        ItemResult r;
        r.status = ItemStatus::Ok;
        return r;
    };
    const auto out = run_pool(items({"a", "b", "c"}), PoolOptions{}, bad);
    EXPECT_EQ(out.results[0].status, ItemStatus::Ok);
    EXPECT_EQ(out.results[1].status, ItemStatus::Failed);
    EXPECT_EQ(out.results[1].error, "unknown error");
    EXPECT_EQ(out.results[2].status, ItemStatus::Ok);
}

TEST(BatchPool, EmptyInputReturnsAtOnce) {
    FakeKind fake;
    const auto out = run_pool({}, PoolOptions{}, fake.kind().run);
    EXPECT_TRUE(out.results.empty());
    EXPECT_EQ(fake.calls.load(), 0);
}

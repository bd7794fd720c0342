// SPDX-License-Identifier: GPL-3.0-or-later
// The worker pool: `jobs` threads take items in input order, one at a time. Only the items
// in flight hold analysis memory; finished items leave a small ItemResult behind.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_summary.h"

namespace choreoseg::cli::batch {

struct PoolOptions {
    unsigned jobs = 1;
    bool fail_fast = false;  // stop taking items after the first failed one
    // Set asynchronously (by a signal handler) to stop taking items; may be null.
    const std::atomic<bool>* interrupt = nullptr;
    // How often the calling thread wakes to check `interrupt` and call on_tick; short so a
    // signal is noticed at once and a progress bar moves smoothly.
    double tick_s = 0.1;
};

struct PoolOutcome {
    std::vector<ItemResult> results;  // one per item, same order; never-started items are skipped
    StopReason stopped = StopReason::None;
};

// Called once per finished item, serialised (never concurrently).
using DoneCallback = std::function<void(const BatchItem&, const ItemResult&)>;
// Called periodically from the calling thread while items run, never at the same time as
// a DoneCallback.
using TickCallback = std::function<void()>;

// Runs `work` over all items. An exception from `work` fails that item only. Items in
// flight when a stop is requested finish; items not yet started become `skipped`.
PoolOutcome run_pool(const std::vector<BatchItem>& items, const PoolOptions& options, const ItemRunner& work,
                     const DoneCallback& on_done = {}, const TickCallback& on_tick = {});

}  // namespace choreoseg::cli::batch

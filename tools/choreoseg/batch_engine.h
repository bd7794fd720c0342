// SPDX-License-Identifier: GPL-3.0-or-later
// One batch run: resume, the pool, atomic result files, the summary. Knows nothing of
// audio or motion; what an item computes comes in as an ItemKind.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_progress.h"
#include "choreoseg/batch_shard.h"
#include "choreoseg/batch_summary.h"

namespace choreoseg::cli::batch {

struct BatchConfig {
    std::string kind_name;  // "segments" or "beats", recorded in the summary
    std::string out_dir;    // created when missing
    unsigned jobs = 1;
    bool fail_fast = false;
    bool resume = false;
    ShardSpec shard;
    std::size_t input_items = 0;  // items in the whole input, before sharding
    const std::atomic<bool>* interrupt = nullptr;
    int (*interrupt_signal)() = nullptr;  // which signal interrupted; may be null
    ProgressReporter* progress = nullptr;  // may be null
};

// Runs `items` (already sharded) and writes their result files and the summary
// (<out>/summary[.shard-K-of-N].{json,csv}). Returns the summary; exit_code(summary)
// is the process's exit status. Throws InputError when the output directory is unusable.
Summary run_batch(const std::vector<BatchItem>& items, const ItemKind& kind, const BatchConfig& config);

}  // namespace choreoseg::cli::batch

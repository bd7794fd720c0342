// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg batch` once its flags are parsed: input listing, sharding, the run or the
// merge, and the exit status. Separate from cmd_batch.cpp so tests can drive it with a
// fake ItemKind in-process.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_manifest.h"
#include "choreoseg/batch_progress.h"

namespace choreoseg::cli::batch {

struct BatchCliOptions {
    std::string input;  // directory or manifest CSV; empty with --merge
    std::string out_dir;
    bool beats_only = false;
    bool recursive = false;
    unsigned jobs = 0;  // 0: the machine's cores
    bool fail_fast = false;
    bool resume = false;
    std::string shard;  // "K/N"; empty for the whole input
    std::vector<std::string> merge;
    bool quiet = false;
};

// The analysis an item runs in each mode; nullopt when that analysis is not built.
using KindFactory = std::function<std::optional<ItemKind>(BatchMode)>;

// The items the input lists (directory pairing or manifest), before sharding.
// Warnings go to `err` unless quiet.
std::vector<BatchItem> list_items(const BatchCliOptions& options, std::ostream& err);

// Runs the command; returns the exit status. Messages go to `err`; `err_fd` is the file
// descriptor behind it, for the signal handler's note and terminal detection. Bad input throws InputError (exit 1);
// bad flag combinations throw CLI::ValidationError (exit 2).
int run_batch_cli(const BatchCliOptions& options, const KindFactory& kinds, std::ostream& err,
                  std::optional<ProgressStyle> style = std::nullopt, int err_fd = 2);

}  // namespace choreoseg::cli::batch

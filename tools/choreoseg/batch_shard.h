// SPDX-License-Identifier: GPL-3.0-or-later
// --shard K/N: the K-th of N deterministic slices of the input, so the same command line
// runs as a Slurm job array or under GNU parallel and the shards cover every item once.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

struct ShardSpec {
    std::size_t k = 1;  // 1-based
    std::size_t n = 1;
    bool whole() const { return n == 1; }
};

// Parses "K/N" with 1 <= K <= N; throws std::invalid_argument with a usage message.
ShardSpec parse_shard(const std::string& text);

// Items whose index i has i % N == K - 1: round-robin rather than contiguous, so a shard
// does not collect all the long dances of one folder. Depends only on the input order.
std::vector<BatchItem> select_shard(const std::vector<BatchItem>& items, const ShardSpec& shard);

// "summary" for the whole input, "summary.shard-K-of-N" for a shard, so shards can share
// one output directory.
std::string summary_basename(const ShardSpec& shard);

}  // namespace choreoseg::cli::batch

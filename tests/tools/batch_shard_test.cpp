// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <set>

#include "choreoseg/batch_shard.h"

using namespace choreoseg::cli::batch;

namespace {
std::vector<BatchItem> items(std::size_t n) {
    std::vector<BatchItem> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        v[i].index = i;
        v[i].id = std::string("item").append(std::to_string(i));
    }
    return v;
}
}  // namespace

TEST(BatchShard, ParsesKOverN) {
    const ShardSpec s = parse_shard("2/8");
    EXPECT_EQ(s.k, 2u);
    EXPECT_EQ(s.n, 8u);
    EXPECT_FALSE(s.whole());
    EXPECT_TRUE(parse_shard("1/1").whole());
}

TEST(BatchShard, RejectsMalformedShards) {
    for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "a/b", "1/3/5", "-1/3", " 1/3", "1/3x"})
        EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(BatchShard, ShardsAreDisjointAndCoverEveryItemOnce) {
    const auto all = items(31);
    for (std::size_t n : {1u, 2u, 3u, 7u, 40u}) {
        std::multiset<std::string> seen;
        for (std::size_t k = 1; k <= n; ++k)
            for (const auto& item : select_shard(all, ShardSpec{k, n})) seen.insert(item.id);
        EXPECT_EQ(seen.size(), all.size()) << n;
        for (const auto& item : all) EXPECT_EQ(seen.count(item.id), 1u) << item.id << " n=" << n;
    }
}

TEST(BatchShard, SliceIsRoundRobinOverInputOrder) {
    const auto s = select_shard(items(10), ShardSpec{2, 3});
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].index, 1u);
    EXPECT_EQ(s[1].index, 4u);
    EXPECT_EQ(s[2].index, 7u);
}

TEST(BatchShard, SummaryNamesDifferPerShard) {
    EXPECT_EQ(summary_basename(ShardSpec{}), "summary");
    EXPECT_EQ(summary_basename(ShardSpec{3, 4}), "summary.shard-3-of-4");
}

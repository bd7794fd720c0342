// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_shard.h"

#include <charconv>
#include <stdexcept>

namespace choreoseg::cli::batch {

namespace {
bool parse_count(const std::string& s, std::size_t& out) {
    const char* end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data(), end, out);
    return !s.empty() && ec == std::errc() && ptr == end;
}
}  // namespace

ShardSpec parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    ShardSpec spec;
    if (slash == std::string::npos || !parse_count(text.substr(0, slash), spec.k) ||
        !parse_count(text.substr(slash + 1), spec.n) || spec.n < 1 || spec.k < 1 || spec.k > spec.n)
        throw std::invalid_argument("--shard expects K/N with 1 <= K <= N, got \"" + text + "\"");
    return spec;
}

std::vector<BatchItem> select_shard(const std::vector<BatchItem>& items, const ShardSpec& shard) {
    std::vector<BatchItem> out;
    for (const auto& item : items)
        if (item.index % shard.n == shard.k - 1) out.push_back(item);
    return out;
}

std::string summary_basename(const ShardSpec& shard) {
    if (shard.whole()) return "summary";
    return "summary.shard-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n);
}

}  // namespace choreoseg::cli::batch

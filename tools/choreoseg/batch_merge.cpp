// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "choreoseg/cli_common.h"

namespace choreoseg::cli::batch {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> summary_files(const std::string& input) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
        require_readable_file(input);
        return {fs::path(input)};
    }
    static const std::regex shard_name(R"(summary\.shard-[0-9]+-of-[0-9]+\.json)");
    std::vector<fs::path> shards;
    for (const auto& e : fs::directory_iterator(input))
        if (e.is_regular_file() && std::regex_match(e.path().filename().string(), shard_name))
            shards.push_back(e.path());
    std::sort(shards.begin(), shards.end());
    if (!shards.empty()) return shards;
    const fs::path whole = fs::path(input) / "summary.json";
    if (!fs::exists(whole)) throw InputError(input + ": no summary.json or summary.shard-*.json in this directory");
    return {whole};
}

Summary load(const fs::path& file) {
    require_readable_file(file.string());
    std::ifstream in(file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(ss.str());
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    return summary_from_json(j, file.string());
}

}  // namespace

Summary merge_summaries(const std::vector<std::string>& inputs, const std::string& out_dir) {
    std::vector<std::pair<fs::path, Summary>> parts;
    for (const auto& input : inputs)
        for (const auto& file : summary_files(input)) parts.emplace_back(file, load(file));
    if (parts.empty()) throw InputError("--merge: no summaries given");

    Summary merged;
    merged.kind = parts.front().second.kind;
    const std::size_t n = parts.front().second.shard.n;
    std::map<std::size_t, fs::path> shard_seen;
    std::map<std::string, fs::path> id_seen;
    const fs::path out_abs = fs::absolute(out_dir).lexically_normal();
    for (auto& [file, part] : parts) {
        if (part.kind != merged.kind)
            throw InputError(file.string() + ": holds " + part.kind + " results, " + parts.front().first.string() +
                             " holds " + merged.kind);
        if (part.shard.n != n)
            throw InputError(file.string() + ": shard of " + std::to_string(part.shard.n) + ", " +
                             parts.front().first.string() + " is a shard of " + std::to_string(n));
        if (n > 1) {
            if (const auto [it, fresh] = shard_seen.emplace(part.shard.k, file); !fresh)
                throw InputError(file.string() + ": shard " + std::to_string(part.shard.k) + "/" +
                                 std::to_string(n) + " already read from " + it->second.string());
            merged.input_items = part.input_items;
        } else {
            merged.input_items += part.input_items;
        }
        const fs::path part_dir = fs::absolute(file).parent_path().lexically_normal();
        for (auto& row : part.rows) {
            if (const auto [it, fresh] = id_seen.emplace(row.id, file); !fresh)
                throw InputError(file.string() + ": id \"" + row.id + "\" also in " + it->second.string());
            if (!row.result_file.empty())
                row.result_file = (part_dir / row.result_file).lexically_relative(out_abs).string();
            merged.rows.push_back(std::move(row));
        }
        merged.wall_seconds = std::max(merged.wall_seconds, part.wall_seconds);
        merged.jobs = std::max(merged.jobs, part.jobs);
        merged.resumed += part.resumed;
        merged.rerun += part.rerun;
    }
    if (n > 1)
        for (std::size_t k = 1; k <= n; ++k)
            if (!shard_seen.count(k))
                throw InputError("--merge: shard " + std::to_string(k) + "/" + std::to_string(n) +
                                 " missing (read: " + std::to_string(shard_seen.size()) + " shard summaries)");
    std::stable_sort(merged.rows.begin(), merged.rows.end(),
                     [](const SummaryRow& a, const SummaryRow& b) { return a.index < b.index; });
    return merged;
}

}  // namespace choreoseg::cli::batch

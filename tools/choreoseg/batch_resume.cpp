// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_resume.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace choreoseg::cli::batch {

namespace fs = std::filesystem;

std::optional<ItemResult> recall_complete_result(const BatchItem& item, const ItemKind& kind,
                                                 const std::string& result_path) {
    std::error_code ec;
    if (!fs::is_regular_file(result_path, ec)) return std::nullopt;
    std::ifstream in(result_path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
        const auto stored = nlohmann::json::parse(ss.str());
        ItemResult r = kind.recall(item, stored);
        r.seconds.reset();
        r.result_json.clear();
        return r;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void remove_stale_temporaries(const std::string& dir, const std::set<std::string>& names) {
    constexpr std::size_t kSuffixChars = 6;  // mkstemp's XXXXXX
    const std::string marker = ".tmp.";
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() < 1 + marker.size() + kSuffixChars || name.front() != '.') continue;
        const std::size_t marker_at = name.size() - kSuffixChars - marker.size();
        if (name.compare(marker_at, marker.size(), marker) != 0) continue;
        if (!names.count(name.substr(1, marker_at - 1))) continue;
        std::error_code rm;
        fs::remove(it->path(), rm);
    }
}

}  // namespace choreoseg::cli::batch

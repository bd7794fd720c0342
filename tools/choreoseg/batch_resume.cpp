// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_resume.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "choreoseg/batch_provenance.h"

namespace choreoseg::cli::batch {

namespace fs = std::filesystem;

Recall recall_complete_result(const BatchItem& item, const ItemKind& kind, const std::string& result_path,
                              const nlohmann::json& provenance) {
    Recall out;
    std::error_code ec;
    // A missing or truncated result (a killed run) is simply run, without a note, so a
    // resumed run ends with the summary an uninterrupted one would have written.
    if (!fs::is_regular_file(result_path, ec)) return out;
    std::ifstream in(result_path, std::ios::binary);
    if (!in) return out;
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
        const auto stored = nlohmann::json::parse(ss.str());
        out.rerun_reason = provenance_change(stored, provenance);
        if (!out.rerun_reason.empty()) return out;
        ItemResult r = kind.recall(item, stored);
        r.seconds.reset();
        r.result_json.clear();
        if (const auto w = stored.find(kWarningsKey); w != stored.end() && w->is_array())
            for (const auto& line : *w) r.warnings.push_back(line.get<std::string>());
        out.result = std::move(r);
    } catch (const std::exception&) {
    }
    return out;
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

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_manifest.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "choreoseg/batch_csv.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/core/quote_input.h"

namespace choreoseg::cli::batch {

namespace {

namespace fs = std::filesystem;

// Meters a dancer counts in; anything else in the column is a typo.
constexpr int kMinMeter = 2;
constexpr int kMaxMeter = 12;

const std::vector<std::string>& known_columns() {
    static const std::vector<std::string> cols{"id",           "mocap",           "audio",     "offset_s", "bpm",
                                               "first_beat_s", "first_downbeat_s", "check_bpm", "meter",    "truth"};
    return cols;
}

// A cell as an error message shows it: a quoted CSV field may hold line breaks, and an
// error is one line of UTF-8 (found by fuzzing), so such bytes are escaped.
std::string shown(const std::string& cell) {
    constexpr std::size_t kMaxShown = 60;
    return printable_text(cell, kMaxShown);
}

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
}

class RowReader {
public:
    RowReader(const std::string& file, const CsvRecord& rec, const std::map<std::string, std::size_t>& cols)
        : file_(file), rec_(rec), cols_(cols) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(file_ + ":" + std::to_string(rec_.line) + ": " + what);
    }

    const std::string* cell(const std::string& name) const {
        const auto it = cols_.find(name);
        if (it == cols_.end()) return nullptr;
        return &rec_.fields[it->second];
    }

    std::optional<double> number(const std::string& name) const {
        const std::string* c = cell(name);
        if (!c || c->empty()) return std::nullopt;
        double v = 0.0;
        const char* end = c->data() + c->size();
        const auto [ptr, ec] = std::from_chars(c->data(), end, v);
        if (ec != std::errc() || ptr != end || !std::isfinite(v))
            fail(name + " \"" + shown(*c) + "\" is not a number");
        return v;
    }

    std::optional<double> positive(const std::string& name) const {
        const auto v = number(name);
        if (v && *v <= 0.0) fail(name + " must be positive, got " + shown(rec_.fields[cols_.at(name)]));
        return v;
    }

    std::optional<int> meter() const {
        const std::string* c = cell("meter");
        if (!c || c->empty()) return std::nullopt;
        int v = 0;
        const char* end = c->data() + c->size();
        const auto [ptr, ec] = std::from_chars(c->data(), end, v);
        if (ec != std::errc() || ptr != end || v < kMinMeter || v > kMaxMeter)
            fail("meter \"" + shown(*c) + "\" is not a whole number of beats per bar (" +
                 std::to_string(kMinMeter) + ".." + std::to_string(kMaxMeter) + ")");
        return v;
    }

private:
    const std::string& file_;
    const CsvRecord& rec_;
    const std::map<std::string, std::size_t>& cols_;
};

std::string resolve(const fs::path& base, const std::string& p) {
    if (p.empty()) return p;
    const fs::path path(p);
    return path.is_absolute() ? path.string() : (base / path).lexically_normal().string();
}

}  // namespace

void check_item_id(const std::string& id, const std::string& where) {
    if (id.empty()) throw InputError(where + ": empty id");
    if (id.find('/') != std::string::npos || id.find('\\') != std::string::npos)
        throw InputError(where + ": id \"" + shown(id) + "\" contains a path separator");
    if (id.front() == '.') throw InputError(where + ": id \"" + shown(id) + "\" starts with '.'");
    for (unsigned char c : id)
        if (c < 0x20 || c == 0x7f) throw InputError(where + ": id contains a control character");
}

std::vector<BatchItem> parse_manifest(const std::string& text, const std::string& manifest_path,
                                      BatchMode mode) {
    const auto records = parse_csv(text, manifest_path);
    if (records.empty()) throw InputError(manifest_path + ": empty manifest (expected a header line)");

    const CsvRecord& header = records.front();
    const std::string at_header = manifest_path + ":" + std::to_string(header.line);
    std::map<std::string, std::size_t> cols;
    for (std::size_t i = 0; i < header.fields.size(); ++i) {
        const std::string& name = header.fields[i];
        bool known = false;
        for (const auto& k : known_columns()) known = known || k == name;
        if (!known)
            throw InputError(at_header + ": unknown column \"" + shown(name) + "\" (known: " + join(known_columns()) + ")");
        if (!cols.emplace(name, i).second) throw InputError(at_header + ": duplicate column \"" + shown(name) + "\"");
    }
    std::vector<std::string> required{"id", "audio"};
    if (mode == BatchMode::Segment) required.push_back("mocap");
    for (const auto& r : required)
        if (!cols.count(r)) throw InputError(at_header + ": missing required column \"" + r + "\"");

    const fs::path base = fs::path(manifest_path).parent_path();
    std::vector<BatchItem> items;
    std::map<std::string, std::size_t> id_line;
    for (std::size_t r = 1; r < records.size(); ++r) {
        const CsvRecord& rec = records[r];
        const RowReader row(manifest_path, rec, cols);
        if (rec.fields.size() != header.fields.size())
            row.fail(std::to_string(rec.fields.size()) + " fields, but the header has " +
                     std::to_string(header.fields.size()));
        BatchItem item;
        item.index = items.size();
        item.id = *row.cell("id");
        check_item_id(item.id, manifest_path + ":" + std::to_string(rec.line));
        if (const auto [it, fresh] = id_line.emplace(item.id, rec.line); !fresh)
            row.fail("duplicate id \"" + item.id + "\" (first on line " + std::to_string(it->second) + ")");
        item.audio = resolve(base, *row.cell("audio"));
        if (mode == BatchMode::Segment) {
            item.mocap = resolve(base, *row.cell("mocap"));
            if (item.mocap.empty()) row.fail("empty mocap path");
        }
        item.offset_s = row.number("offset_s");
        item.bpm = row.positive("bpm");
        item.first_beat_s = row.number("first_beat_s");
        // A take without its soundtrack is segmented on a grid built from the tempo by hand.
        if (item.audio.empty() && (mode == BatchMode::BeatsOnly || !item.bpm || !item.first_beat_s))
            row.fail(mode == BatchMode::BeatsOnly ? "empty audio path"
                                                  : "empty audio path (a take without its soundtrack needs bpm "
                                                    "and first_beat_s)");
        if (!item.audio.empty() && item.first_beat_s)
            row.fail("first_beat_s builds the grid of a take without audio; this row has audio");
        item.first_downbeat_s = row.number("first_downbeat_s");
        if (item.first_downbeat_s && *item.first_downbeat_s < 0)
            row.fail("first_downbeat_s must be a time (s) of at least 0");
        item.check_bpm = row.positive("check_bpm");
        item.meter = row.meter();
        if (const std::string* t = row.cell("truth")) item.truth = resolve(base, *t);
        items.push_back(std::move(item));
    }
    return items;
}

std::vector<BatchItem> read_manifest(const std::string& manifest_path, BatchMode mode) {
    require_readable_file(manifest_path);
    std::ifstream in(manifest_path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw InputError(manifest_path + ": read failed");
    return parse_manifest(ss.str(), manifest_path, mode);
}

}  // namespace choreoseg::cli::batch

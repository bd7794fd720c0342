// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/eval/time_list_reader.h"
#include "choreoseg/core/json_scan.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

#include "choreoseg/core/quote_input.h"

namespace choreoseg::fusion {

namespace {

using json = nlohmann::json;

std::string located(const std::string& name, std::size_t line, const std::string& problem) {
    return name + ":" + std::to_string(line) + ": " + problem;
}

// Shortest round-trip spelling, for messages that quote a time.
std::string show(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

// Quotes a field in a message, shortened so an error stays one readable line.
std::string quoted(std::string_view s) { return quote_input(s); }

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

// A decimal number filling the whole field; nullopt otherwise (NaN/Inf are numbers here and
// are rejected by the caller with a clearer message).
std::optional<double> parse_double(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

// Accumulates times, enforcing what every format shares.
class TimeCollector {
public:
    explicit TimeCollector(const TimeListOptions& options) : options_(options) {}

    // `where` prefixes the problem: "PATH:LINE" or "PATH: beats[3]".
    void add(double t, const std::string& where, std::vector<double>& into) const {
        if (std::isnan(t)) throw TimeListError(where + ": NaN is not a time");
        if (!std::isfinite(t)) throw TimeListError(where + ": infinite time");
        if (t < options_.min_time_s)
            throw TimeListError(where + (options_.min_time_s == 0.0 ? ": negative time " + show(t)
                                                                    : ": time " + show(t) + " is before " +
                                                                          show(options_.min_time_s) + " s"));
        if (t > options_.max_time_s)
            throw TimeListError(where + ": time " + show(t) + " s is beyond the limit of " +
                                show(options_.max_time_s) + " s (milliseconds given as seconds?)");
        if (!options_.sort_times && !into.empty() && !(t > into.back()))
            throw TimeListError(where + ": time " + show(t) + " is not after the previous time " +
                                show(into.back()) + " (times must increase)");
        into.push_back(t);
    }

    const TimeListOptions& options() const { return options_; }

private:
    const TimeListOptions& options_;
};

// ---- line formats ---------------------------------------------------------------------------

struct Line {
    std::size_t number = 0;
    std::string_view text;  // comment and surrounding blanks removed; never empty
};

std::vector<Line> content_lines(std::string_view text, const std::string& name,
                                const TimeListOptions& options) {
    std::vector<Line> lines;
    std::size_t number = 0;
    while (!text.empty()) {
        ++number;
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        if (line.size() > options.max_line_bytes)
            throw TimeListError(located(name, number, "line longer than " +
                                                          std::to_string(options.max_line_bytes) +
                                                          " bytes"));
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        line = trim(line);
        if (!line.empty()) lines.push_back({number, line});
    }
    return lines;
}

std::vector<std::string_view> split(std::string_view s, bool (*is_sep)(char)) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && is_sep(s[i])) ++i;
        if (i == s.size()) break;
        std::size_t j = i;
        while (j < s.size() && !is_sep(s[j])) ++j;
        out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_tab(char c) { return c == '\t'; }

double number_field(std::string_view field, const std::string& where, const char* what) {
    const auto v = parse_double(field);
    if (!v) throw TimeListError(where + ": " + what + " " + quoted(field) + " is not a number");
    return *v;
}

// A beat's position in its bar: a whole number from 1 (the downbeat).
bool is_downbeat_position(std::string_view field, const std::string& where) {
    const double p = number_field(field, where, "position");
    if (!(std::isfinite(p) && p >= 1.0 && p == std::floor(p)))
        throw TimeListError(where + ": position " + quoted(field) +
                            " is not a whole number from 1 (1 = downbeat)");
    return p == 1.0;
}

TimeList parse_whitespace_lines(const std::vector<Line>& lines, const std::string& name,
                                const TimeListOptions& options) {
    TimeList out;
    const TimeCollector collect(options);
    const std::size_t first_fields = split(lines.front().text, is_blank).size();
    out.format = first_fields == 1   ? TimeListFormat::Lines
                 : first_fields == 2 ? TimeListFormat::Positions
                                     : TimeListFormat::Labels;
    if (out.format == TimeListFormat::Positions) out.downbeats.emplace();
    for (const Line& line : lines) {
        const std::string where = name + ":" + std::to_string(line.number);
        // Audacity separates label fields with tabs; the label text may hold spaces.
        const auto fields = out.format == TimeListFormat::Labels ? split(line.text, is_tab)
                                                                 : split(line.text, is_blank);
        switch (out.format) {
            case TimeListFormat::Lines:
                if (fields.size() != 1)
                    throw TimeListError(where + ": expected one time per line, as on line " +
                                        std::to_string(lines.front().number));
                break;
            case TimeListFormat::Positions:
                if (fields.size() != 2)
                    throw TimeListError(where + ": expected 'time position', as on line " +
                                        std::to_string(lines.front().number));
                break;
            default:
                if (fields.size() < 2)
                    throw TimeListError(where + ": expected 'start<TAB>end<TAB>label', as on line " +
                                        std::to_string(lines.front().number));
                break;
        }
        const double t = number_field(fields[0], where, "time");
        if (out.format == TimeListFormat::Labels) {
            const double end = number_field(fields[1], where, "label end");
            if (!(end >= t)) throw TimeListError(where + ": label ends before it starts");
        }
        collect.add(t, where, out.times);
        if (out.format == TimeListFormat::Positions && is_downbeat_position(fields[1], where))
            out.downbeats->push_back(t);
    }
    return out;
}

std::string_view unquote(std::string_view s) {
    s = trim(s);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

// Splits a CSV row at commas, keeping empty cells (split() would drop them).
std::vector<std::string_view> csv_cells(std::string_view row) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = row.find(',', start);
        cells.push_back(unquote(row.substr(start, comma == std::string_view::npos ? row.npos
                                                                                    : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}

TimeList parse_csv(const std::vector<Line>& lines, const std::string& name,
                   const TimeListOptions& options) {
    TimeList out;
    out.format = TimeListFormat::Csv;
    const TimeCollector collect(options);
    const auto header = csv_cells(lines.front().text);
    const auto column = [&](std::string_view want) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == want) return i;
        return std::nullopt;
    };
    // A table of segments gives its starts, and its last end closes the last segment.
    const bool segments = !column("time_s") && column("start_time_s");
    const auto time_col = segments ? column("start_time_s") : column("time_s");
    const auto end_col = segments ? column("end_time_s") : std::nullopt;
    if (!time_col)
        throw TimeListError(located(name, lines.front().number,
                                    "CSV header has no 'time_s' (or 'start_time_s') column"));
    std::optional<double> last_end;
    const auto position_col = column("position");
    if (position_col) out.downbeats.emplace();
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const std::string where = name + ":" + std::to_string(lines[i].number);
        const auto cells = csv_cells(lines[i].text);
        if (cells.size() != header.size())
            throw TimeListError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                                std::to_string(header.size()));
        const double t = number_field(cells[*time_col], where, "time_s");
        collect.add(t, where, out.times);
        if (position_col && is_downbeat_position(cells[*position_col], where))
            out.downbeats->push_back(t);
        if (end_col) last_end = number_field(cells[*end_col], where, "end_time_s");
    }
    if (last_end && (out.times.empty() || *last_end > out.times.back()))
        collect.add(*last_end, name + ":" + std::to_string(lines.back().number), out.times);
    return out;
}

// ---- JSON ----------------------------------------------------------------------------------

// Refuses deep nesting before the parser builds (and later tears down) the tree.
void check_json_depth(std::string_view text, const std::string& name, int max_depth) {
    if (const auto at = json_too_deep_at(text, max_depth))
        throw TimeListError(located(name, line_of_byte(text, *at),
                                    "JSON nested deeper than " + std::to_string(max_depth) + " levels"));
}

std::vector<double> json_times(const json& array, const std::string& where,
                               const TimeCollector& collect) {
    if (!array.is_array()) throw TimeListError(where + ": expected an array of times");
    std::vector<double> times;
    for (std::size_t i = 0; i < array.size(); ++i) {
        const json& item = array[i];
        const std::string at = where + "[" + std::to_string(i) + "]";
        const json* value = &item;
        const std::string& field = collect.options().json_time_field;
        if (item.is_object()) {
            const auto it = item.find(field);
            if (it == item.end()) throw TimeListError(at + ": object has no \"" + field + "\"");
            value = &*it;
        }
        if (!value->is_number())
            throw TimeListError(at + ": expected a number or an object with \"" + field + "\"");
        collect.add(value->get<double>(), at, times);
    }
    return times;
}

TimeList parse_json(std::string_view text, const std::string& name, const TimeListOptions& options) {
    check_json_depth(text, name, options.max_json_depth);
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        const std::size_t byte = e.byte == 0 ? 0 : e.byte - 1;
        throw TimeListError(located(name, line_of_byte(text, byte), "invalid JSON: " + json_error_reason(e.what())));
    } catch (const json::exception& e) {
        // Not a syntax error but a value the parser cannot hold (out_of_range.406: a number
        // beyond double's range). nlohmann gives no position for these. Found by fuzzing.
        throw TimeListError(name + ": invalid JSON: " + json_error_reason(e.what()));
    }
    const TimeCollector collect(options);
    TimeList out;
    out.format = TimeListFormat::Json;
    if (doc.is_array()) {
        out.times = json_times(doc, name + ": top-level array", collect);
        return out;
    }
    if (!doc.is_object())
        throw TimeListError(name + ": expected a JSON array of times or an object with \"" +
                            options.json_key + "\"");
    const auto events = doc.find(options.json_key);
    if (events == doc.end())
        throw TimeListError(name + ": JSON object has no \"" + options.json_key + "\" array");
    out.times = json_times(*events, name + ": " + options.json_key, collect);
    if (const auto d = doc.find("downbeats"); d != doc.end() && !d->is_null())
        out.downbeats = json_times(*d, name + ": downbeats", collect);
    if (const auto t = doc.find("tempo"); t != doc.end() && !t->is_null()) {
        const json* bpm = &*t;
        if (t->is_object()) {
            const auto b = t->find("bpm");
            if (b == t->end() || b->is_null()) return out;
            bpm = &*b;
        }
        if (!bpm->is_number() || !std::isfinite(bpm->get<double>()) || !(bpm->get<double>() > 0.0))
            throw TimeListError(name + ": tempo.bpm must be a positive number or null");
        out.bpm = bpm->get<double>();
    }
    return out;
}

std::string read_capped(const std::string& path, std::size_t max_bytes) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw TimeListError(path + ": " + std::strerror(errno));
    std::string data;
    char buf[1 << 16];
    for (;;) {
        const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
        if (n > 0) {
            if (data.size() + n > max_bytes)
                throw TimeListError(path + ": larger than " + std::to_string(max_bytes) +
                                    " bytes; not an annotation file");
            data.append(buf, n);
        }
        if (n < sizeof buf) {
            if (std::ferror(f.get())) throw TimeListError(path + ": read error: " + std::strerror(errno));
            break;
        }
    }
    return data;
}

std::string_view without_bom(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    return text;
}

}  // namespace

const char* format_name(TimeListFormat f) {
    switch (f) {
        case TimeListFormat::Lines: return "lines";
        case TimeListFormat::Positions: return "positions";
        case TimeListFormat::Labels: return "labels";
        case TimeListFormat::Csv: return "csv";
        case TimeListFormat::Json: return "json";
    }
    return "unknown";
}

namespace {
TimeList parse_any(std::string_view text, const std::string& name, const TimeListOptions& options) {
    text = without_bom(text);
    if (text.find('\0') != std::string_view::npos)
        throw TimeListError(located(name, line_of_byte(text, text.find('\0')),
                                    "binary data (NUL byte); expected a text file of times"));
    const std::size_t first = text.find_first_not_of(" \t\r\n\v\f");
    if (first != std::string_view::npos && (text[first] == '[' || text[first] == '{'))
        return parse_json(text, name, options);
    const auto lines = content_lines(text, name, options);
    if (lines.empty()) return {};
    if (lines.front().text.find(',') != std::string_view::npos) return parse_csv(lines, name, options);
    return parse_whitespace_lines(lines, name, options);
}

void sort_unique(std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}
}  // namespace

TimeList parse_time_list(std::string_view text, const std::string& name, const TimeListOptions& options) {
    TimeList out = parse_any(text, name, options);
    if (options.sort_times) {
        sort_unique(out.times);
        if (out.downbeats) sort_unique(*out.downbeats);
    }
    return out;
}

TimeList read_time_list(const std::string& path, const TimeListOptions& options) {
    const std::string data = read_capped(path, options.max_file_bytes);
    return parse_time_list(data, path, options);
}

double parse_bpm_text(std::string_view text, const std::string& name) {
    TimeListOptions options;
    const auto lines = content_lines(without_bom(text), name, options);
    if (lines.empty()) throw TimeListError(name + ": no tempo in the file");
    if (lines.size() > 1)
        throw TimeListError(located(name, lines[1].number, "expected a single tempo (BPM)"));
    const std::string where = name + ":" + std::to_string(lines.front().number);
    const double bpm = number_field(lines.front().text, where, "tempo");
    if (!(std::isfinite(bpm) && bpm > 0.0))
        throw TimeListError(where + ": tempo must be a positive number of beats per minute");
    return bpm;
}

double read_bpm_file(const std::string& path) {
    constexpr std::size_t kMaxBpmFileBytes = 4096;  // one number and a comment or two
    return parse_bpm_text(read_capped(path, kMaxBpmFileBytes), path);
}

}  // namespace choreoseg::fusion

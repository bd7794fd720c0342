// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/fusion/boundary.h"

namespace choreoseg::cli {

using nlohmann::json;

namespace {
json optional_index(const std::optional<std::size_t>& i) { return i ? json(*i) : json(nullptr); }

std::string fixed(double v, int digits = 6) {
    std::ostringstream ss;
    ss.setf(std::ios::fixed);
    ss.precision(digits);
    ss << v;
    return ss.str();
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}
}  // namespace

json report_to_json(const SegmentReport& r) {
    json j;
    j["mocap"] = {{"path", r.mocap.path},
                  {"format", r.mocap.format},
                  {"frames", r.mocap.frames},
                  {"fps", r.mocap.fps}};
    j["audio"] = r.audio;
    j["grid"] = r.grid;
    j["offset_s"] = r.offset_s;
    if (r.offset_estimate) j["offset_estimate"] = *r.offset_estimate;
    j["method"] = r.method;
    j["parameters"] = r.parameters;
    json bs = json::array();
    for (const auto& b : r.segmentation.boundaries) {
        json src = json::array();
        for (auto s : b.sources) src.push_back(fusion::source_name(s));
        bs.push_back({{"time_s", b.time_s},
                      {"audio_time_s", b.audio_time_s},
                      {"frame", b.frame},
                      {"beat", optional_index(b.beat)},
                      {"sources", src}});
    }
    j["boundaries"] = bs;
    json segs = json::array();
    for (const auto& s : r.segmentation.segments) {
        segs.push_back({{"start_s", s.start_s},
                        {"end_s", s.end_s},
                        {"start_frame", s.start_frame},
                        {"end_frame", s.end_frame},
                        {"beats", s.beats},
                        {"start_beat", optional_index(s.start_beat)},
                        {"label", s.label}});
    }
    j["segments"] = segs;
    return j;
}

std::string segments_csv(const SegmentReport& r) {
    std::string out =
        "index,start_s,end_s,audio_start_s,audio_end_s,start_frame,end_frame,beats,start_beat,"
        "label\n";
    std::size_t i = 0;
    for (const auto& s : r.segmentation.segments) {
        out += std::to_string(i++) + "," + fixed(s.start_s) + "," + fixed(s.end_s) + "," +
               fixed(s.start_s + r.offset_s) + "," + fixed(s.end_s + r.offset_s) + "," +
               std::to_string(s.start_frame) + "," + std::to_string(s.end_frame) + "," +
               fixed(s.beats, 2) + "," +
               (s.start_beat ? std::to_string(*s.start_beat) : std::string()) + "," +
               csv_field(s.label) + "\n";
    }
    return out;
}

std::string segments_labels(const SegmentReport& r) {
    std::string out;
    for (const auto& s : r.segmentation.segments)
        out += fixed(s.start_s + r.offset_s) + "\t" + fixed(s.end_s + r.offset_s) + "\t" + s.label +
               "\n";
    return out;
}

json manual_grid_json(const audio::BeatGrid& g) {
    json j;
    j["tempo"] =
        g.tempo ? json{{"bpm", g.tempo->bpm}, {"confidence", g.tempo->confidence}} : json(nullptr);
    j["meter"] = g.meter;
    j["beats"] = g.beats;
    j["downbeats"] = g.downbeat_times();
    j["eight_counts"] = g.eight_count_times();
    j["tracker"] = "manual";
    return j;
}

namespace {
std::vector<double> numbers(const json& a) {
    std::vector<double> out;
    if (!a.is_array()) return out;
    for (const auto& x : a) {
        if (x.is_number())
            out.push_back(x.get<double>());
        else if (x.is_object() && x.contains("time_s") && x["time_s"].is_number())
            out.push_back(x["time_s"].get<double>());
    }
    return out;
}

// Index of each time of `subset` in `beats` (nearest within a millisecond).
std::vector<std::size_t> indices_of(const std::vector<double>& beats,
                                    const std::vector<double>& subset) {
    std::vector<std::size_t> out;
    for (double t : subset) {
        for (std::size_t i = 0; i < beats.size(); ++i)
            if (std::fabs(beats[i] - t) < 1e-3) {
                if (out.empty() || out.back() < i) out.push_back(i);
                break;
            }
    }
    return out;
}
}  // namespace

std::optional<audio::BeatGrid> grid_from_json(const json& j) {
    if (!j.is_object() || !j.contains("beats")) return std::nullopt;
    audio::BeatGrid g;
    g.beats = numbers(j["beats"]);
    if (j.contains("meter") && j["meter"].is_number_integer()) g.meter = j["meter"].get<int>();
    if (j.contains("tempo") && j["tempo"].is_object() && j["tempo"].contains("bpm"))
        g.tempo = audio::Tempo{j["tempo"].value("bpm", 0.0), j["tempo"].value("confidence", 0.0)};
    if (j.contains("downbeats")) g.downbeat_indices = indices_of(g.beats, numbers(j["downbeats"]));
    if (j.contains("eight_counts"))
        g.eight_count_indices = indices_of(g.beats, numbers(j["eight_counts"]));
    try {
        g.validate();
    } catch (const std::exception&) {
        return std::nullopt;
    }
    return g;
}

namespace {
std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream ss(s);
    while (std::getline(ss, cur, sep)) out.push_back(trim(cur));
    if (!s.empty() && s.back() == sep) out.push_back("");
    return out;
}

bool parse_number(const std::string& s, double& v) {
    if (s.empty()) return false;
    std::size_t used = 0;
    try {
        v = std::stod(s, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == s.size() && std::isfinite(v);
}

BoundaryFile from_json(const std::string& path, const json& j, const std::string& timeline) {
    BoundaryFile f;
    if (j.is_array()) {
        f.times_s = numbers(j);
        if (f.times_s.size() != j.size())
            throw InputError(path + ": expected an array of times in seconds");
        return f;
    }
    if (!j.is_object() || !j.contains("boundaries") || !j["boundaries"].is_array())
        throw InputError(path + ": JSON without a \"boundaries\" array");
    const char* key = timeline == "mocap" ? "time_s" : "audio_time_s";
    for (const auto& b : j["boundaries"]) {
        if (b.is_number())
            f.times_s.push_back(b.get<double>());
        else if (b.is_object() && b.contains(key) && b[key].is_number())
            f.times_s.push_back(b[key].get<double>());
        else
            throw InputError(path + ": a boundary without a numeric \"" + key + "\"");
    }
    if (j.contains("grid")) f.grid = grid_from_json(j["grid"]);
    return f;
}

BoundaryFile from_text(const std::string& path, std::istream& in) {
    BoundaryFile f;
    std::string line;
    std::size_t line_no = 0;
    long time_col = -1, end_col = -1;
    char sep = ',';
    double last_end = NAN;
    while (std::getline(in, line)) {
        ++line_no;
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        if (time_col < 0 && end_col < 0) {
            sep = line.find(',') != std::string::npos ? ',' : '\t';
            const auto cols = split(line, sep);
            double v;
            if (!parse_number(cols[0], v)) {  // a header line
                for (std::size_t c = 0; c < cols.size(); ++c) {
                    if (cols[c] == "time_s" || (cols[c] == "start_time_s" && time_col < 0))
                        time_col = static_cast<long>(c);
                    if (cols[c] == "end_time_s") end_col = static_cast<long>(c);
                }
                if (time_col < 0)
                    throw InputError(path + ":" + std::to_string(line_no) +
                                     ": no time_s column in the header");
                if (cols[static_cast<std::size_t>(time_col)] == "time_s") end_col = -1;
                continue;
            }
            time_col = 0;  // a bare list: the first column is the time
        }
        const auto cols = split(line, sep);
        double v;
        if (static_cast<std::size_t>(time_col) >= cols.size() ||
            !parse_number(cols[static_cast<std::size_t>(time_col)], v))
            throw InputError(path + ":" + std::to_string(line_no) +
                             ": not a time in seconds: " + line);
        f.times_s.push_back(v);
        if (end_col >= 0 && static_cast<std::size_t>(end_col) < cols.size())
            parse_number(cols[static_cast<std::size_t>(end_col)], last_end);
    }
    // Segment tables (start_time_s, end_time_s): the end of the last segment is a boundary too.
    if (end_col >= 0 && std::isfinite(last_end) &&
        (f.times_s.empty() || last_end > f.times_s.back()))
        f.times_s.push_back(last_end);
    return f;
}
}  // namespace

BoundaryFile read_boundary_file(const std::string& path, const std::string& timeline) {
    require_readable_file(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) throw InputError(path + ": empty file");
    BoundaryFile f;
    if (text[first] == '{' || text[first] == '[') {
        json j;
        try {
            j = json::parse(text);
        } catch (const json::parse_error& e) {
            throw InputError(path + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
        }
        f = from_json(path, j, timeline);
    } else {
        std::istringstream lines(text);
        f = from_text(path, lines);
    }
    std::sort(f.times_s.begin(), f.times_s.end());
    return f;
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/fusion/boundary.h"
#include "choreoseg/fusion/time_list_reader.h"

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
    if (!r.mocap.fps_source.empty()) j["mocap"]["fps_source"] = r.mocap.fps_source;
    if (!r.mocap.offset_source.empty()) j["mocap"]["offset_source"] = r.mocap.offset_source;
    if (!r.mocap.config.empty()) j["mocap"]["config"] = r.mocap.config;
    j["audio"] = r.audio;
    j["grid"] = r.grid;
    if (!r.grid_source.empty()) j["grid_source"] = r.grid_source;
    if (r.sync) j["sync"] = *r.sync;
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
                      {"sources", src},
                      {"confidence", b.confidence ? json(*b.confidence) : json(nullptr)}});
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
    if (!r.segmentation.repetition_change.empty()) {
        // One value per grid beat, null where the beat lies outside the take.
        json rc = json::array();
        for (double v : r.segmentation.repetition_change) rc.push_back(v < 0.0 ? json(nullptr) : json(v));
        j["repetition_change"] = rc;
    }
    if (r.include_candidates) {
        // Every candidate the learned decision weighed, with the features it saw: what
        // tools/train/fit_boundary_model.py fits on.
        json cs = json::array();
        const auto& names = fusion::boundary_feature_names();
        for (const auto& c : r.segmentation.candidates) {
            json f;
            for (std::size_t i = 0; i < names.size(); ++i) f[std::string(names[i])] = c.features[i];
            cs.push_back({{"beat", c.beat},
                          {"audio_time_s", c.audio_time_s},
                          {"features", f},
                          {"beats_since_boundary", c.beats_since_boundary},
                          {"probability", c.probability},
                          {"accepted", c.accepted}});
        }
        j["boundary_candidates"] = cs;
    }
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

BoundaryFile read_boundary_file(const std::string& path, const std::string& timeline) {
    require_readable_file(path);
    fusion::TimeListOptions options;
    options.json_key = "boundaries";
    // On the audio clock a take that starts before its music has boundaries before 0.
    options.json_time_field = timeline == "mocap" ? "time_s" : "audio_time_s";
    options.min_time_s = timeline == "mocap" ? 0.0 : -options.max_time_s;
    options.sort_times = true;
    BoundaryFile f;
    fusion::TimeList list;
    try {
        list = fusion::read_time_list(path, options);
    } catch (const fusion::TimeListError& e) {
        throw InputError(e.what());
    }
    f.times_s = std::move(list.times);
    if (list.format == fusion::TimeListFormat::Json) {
        // A segment JSON carries the grid its boundaries were snapped to (for beat tolerances).
        std::ifstream in(path, std::ios::binary);
        const json j = json::parse(in, nullptr, false);
        if (j.is_object() && j.contains("grid")) f.grid = grid_from_json(j["grid"]);
    }
    return f;
}

}  // namespace choreoseg::cli

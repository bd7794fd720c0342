// SPDX-License-Identifier: GPL-3.0-or-later
// The segment JSON, CSV and label writers (segment_json.h): the pipeline's result, formatted.
#include "segment_json.h"

#include <cmath>
#include <sstream>

#include "choreoseg/fusion/boundary.h"
#include "choreoseg/fusion/boundary_features.h"
#include "detector_params_cli.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"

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

const char* offset_source_name(pipeline::OffsetSource s) {
    switch (s) {
        case pipeline::OffsetSource::Given: return "--offset";
        case pipeline::OffsetSource::Config: return "config.json";
        case pipeline::OffsetSource::Default: break;
    }
    return "default";
}

const char* grid_source_name(pipeline::GridSource s) {
    switch (s) {
        case pipeline::GridSource::Audio: return "audio";
        case pipeline::GridSource::File: return "grid";
        case pipeline::GridSource::Hand: return "hand";
        case pipeline::GridSource::Motion: break;
    }
    return "motion";
}

json offset_decision_json(const pipeline::OffsetDecision& d) {
    json j;
    if (d.basis == pipeline::OffsetDecision::Basis::Beats) {
        j = {{"method", "beats"}, {"min_confidence", d.min_confidence}, {"min_whole_beat_margin", d.min_whole_beat_margin}};
    } else {
        j = {{"method", "events"}};
    }
    if (d.estimate) {
        const auto& e = *d.estimate;
        j["offset_s"] = e.offset_s;
        j["confidence"] = e.confidence;
        j["score"] = e.score;
        j["runner_up_offset_s"] = e.runner_up_offset_s;
        j["runner_up_score"] = e.runner_up_score;
        j["whole_beat_margin"] = e.whole_beat_margin;
    }
    j["accepted"] = d.accepted;
    return j;
}

json sync_json(const fusion::GridSync& s) {
    return {{"motion_bpm", std::round(s.motion_bpm * 100) / 100},
            {"audio_bpm", std::round(s.audio_bpm * 100) / 100},
            {"ratio", std::round(s.ratio * 10000) / 10000},
            {"offset_s", std::round(s.offset_s * 1e4) / 1e4},
            {"confidence", std::round(s.confidence * 1000) / 1000},
            {"on_beat_fraction", std::round(s.on_beat_fraction * 1000) / 1000},
            {"drift_beats", std::round(s.drift_beats * 1000) / 1000},
            {"follows_audio", s.follows_audio},
            {"reason", s.reason}};
}

// null: the grid is as heard (no --audio, --no-count-with-dancer, or no beat in the motion).
json dancer_count_json(const std::optional<pipeline::DancerCount>& d) {
    if (!d) return nullptr;
    return {{"heard_bpm", d->heard_bpm ? json(std::round(*d->heard_bpm * 100) / 100) : json(nullptr)},
            {"moved_beats", d->moved_beats ? json(*d->moved_beats) : json(nullptr)}};
}

json mocap_json(const pipeline::SegmentResult& r) {
    const auto& d = r.description;
    json j = {{"path", d.path}, {"format", d.format}, {"frames", d.frames}, {"fps", d.fps}};
    if (!d.fps_source.empty()) j["fps_source"] = d.fps_source;
    j["offset_source"] = offset_source_name(r.offset_source);
    if (!d.config.empty()) j["config"] = d.config;
    return j;
}

json audio_json(const pipeline::MusicGrid& m) {
    if (!m.audio || m.source == pipeline::GridSource::Motion) return nullptr;
    return heard_grid_json(m)["audio"];
}

json boundaries_json(const fusion::Segmentation& s) {
    json bs = json::array();
    for (const auto& b : s.boundaries) {
        json src = json::array();
        for (auto c : b.sources) src.push_back(fusion::source_name(c));
        bs.push_back({{"time_s", b.time_s},
                      {"audio_time_s", b.audio_time_s},
                      {"frame", b.frame},
                      {"beat", optional_index(b.beat)},
                      {"sources", src},
                      {"confidence", b.confidence ? json(*b.confidence) : json(nullptr)}});
    }
    return bs;
}

json segments_json(const fusion::Segmentation& s) {
    json segs = json::array();
    for (const auto& g : s.segments)
        segs.push_back({{"start_s", g.start_s},
                        {"end_s", g.end_s},
                        {"start_frame", g.start_frame},
                        {"end_frame", g.end_frame},
                        {"beats", g.beats},
                        {"start_beat", optional_index(g.start_beat)},
                        {"label", g.label}});
    return segs;
}

// Every candidate the learned decision weighed, with the features it saw: what
// tools/train/fit_boundary_model.py fits on.
json candidates_json(const fusion::Segmentation& s) {
    json cs = json::array();
    const auto& names = fusion::boundary_feature_names();
    for (const auto& c : s.candidates) {
        json f;
        for (std::size_t i = 0; i < names.size(); ++i) f[std::string(names[i])] = c.features[i];
        cs.push_back({{"beat", c.beat},
                      {"audio_time_s", c.audio_time_s},
                      {"features", f},
                      {"beats_since_boundary", c.beats_since_boundary},
                      {"probability", c.probability},
                      {"accepted", c.accepted}});
    }
    return cs;
}
}  // namespace

json segment_result_json(const pipeline::SegmentResult& r, bool include_candidates) {
    json j;
    j["mocap"] = mocap_json(r);
    j["audio"] = audio_json(r.music);
    j["grid"] = music_grid_json(r.music, r.description, r.offset_s);
    j["grid_source"] = grid_source_name(r.music.source);
    if (r.sync) j["sync"] = sync_json(*r.sync);
    if (r.song) j["dancer_count"] = dancer_count_json(r.dancer_count);
    j["offset_s"] = r.offset_s;
    if (r.offset_decision) j["offset_estimate"] = offset_decision_json(*r.offset_decision);
    j["method"] = fusion::method_name(r.method);
    j["parameters"] = segment_params_json(r.params);
    j["parameters"]["auto_offset"] = r.auto_offset;
    j["parameters"]["offset_range_s"] = r.offset_range_s;
    j["parameters"]["count_with_dancer"] = r.count_with_dancer;
    j["parameters"]["detectors"] = detector_params_json(r.detectors);
    if (r.song) j["parameters"]["tracker"] = tracker_params_json(r.song->analysis);
    j["boundaries"] = boundaries_json(r.segmentation);
    j["segments"] = segments_json(r.segmentation);
    if (!r.segmentation.repetition_change.empty()) {
        // One value per grid beat, null where the beat lies outside the take.
        json rc = json::array();
        for (double v : r.segmentation.repetition_change) rc.push_back(v < 0.0 ? json(nullptr) : json(v));
        j["repetition_change"] = rc;
    }
    if (include_candidates) j["boundary_candidates"] = candidates_json(r.segmentation);
    return j;
}

std::string segments_csv(const pipeline::SegmentResult& r) {
    std::string out =
        "index,start_s,end_s,audio_start_s,audio_end_s,start_frame,end_frame,beats,start_beat,"
        "label\n";
    std::size_t i = 0;
    for (const auto& s : r.segmentation.segments) {
        out += std::to_string(i++) + "," + fixed(s.start_s) + "," + fixed(s.end_s) + "," +
               fixed(s.start_s + r.offset_s) + "," + fixed(s.end_s + r.offset_s) + "," +
               std::to_string(s.start_frame) + "," + std::to_string(s.end_frame) + "," + fixed(s.beats, 2) + "," +
               (s.start_beat ? std::to_string(*s.start_beat) : std::string()) + "," + csv_field(s.label) + "\n";
    }
    return out;
}

std::string segments_labels(const pipeline::SegmentResult& r) {
    std::string out;
    for (const auto& s : r.segmentation.segments)
        out += fixed(s.start_s + r.offset_s) + "\t" + fixed(s.end_s + r.offset_s) + "\t" + s.label + "\n";
    return out;
}

}  // namespace choreoseg::cli

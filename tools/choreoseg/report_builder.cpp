// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "choreoseg/cli_common.h"
#include "choreoseg/eval/boundary_metrics.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/report_truth.h"
#include "choreoseg/report_joint_sides.h"
#include "choreoseg/report_view.h"
#include "choreoseg/fusion/boundary.h"
#include "json_rounding.h"
#include "segment_json.h"

namespace choreoseg::report {

namespace {
using nlohmann::json;

double number(const json& j, const char* key, const std::string& source) {
    if (!j.contains(key) || !j[key].is_number())
        throw cli::InputError(source + ": not a segment JSON (\"" + key + "\" missing or not a number)");
    return j[key].get<double>();
}

std::size_t index(const json& j, const char* key, const std::string& source) {
    const double v = number(j, key, source);
    if (!(v >= 0.0) || v != std::floor(v))
        throw cli::InputError(source + ": \"" + key + "\" must be a whole number >= 0");
    return static_cast<std::size_t>(v);
}

}  // namespace

void fill_from_segmentation(ReportData& d, const json& j, const std::string& source) {
    if (!j.is_object() || !j.contains("boundaries") || !j["boundaries"].is_array() || !j.contains("segments") ||
        !j["segments"].is_array())
        throw cli::InputError(source + ": not a segment JSON (needs \"boundaries\" and \"segments\" arrays)");
    d.offset_s = j.contains("offset_s") && j["offset_s"].is_number() ? j["offset_s"].get<double>() : 0.0;
    d.method = j.value("method", std::string());
    if (j.contains("grid") && j["grid"].is_object()) {
        const auto grid = cli::grid_from_json(j["grid"]);
        if (!grid) throw cli::InputError(source + ": its \"grid\" is not a beats JSON");
        d.beats = grid->beats;
        d.meter = grid->meter;
        d.downbeats = grid->downbeat_indices;
        d.eight_counts = grid->eight_count_indices;
        if (grid->tempo) d.bpm = grid->tempo->bpm;
        else if (grid->beats.size() >= 2)  // a hand-built grid carries no tempo estimate
            d.bpm = 60.0 * static_cast<double>(grid->beats.size() - 1) / (grid->beats.back() - grid->beats.front());
    }
    d.counts = eight_count_numbers(d.beats.size(), d.eight_counts);
    d.boundaries.clear();
    for (const auto& b : j["boundaries"]) {
        ReportBoundary rb;
        rb.time_s = number(b, "audio_time_s", source);
        rb.frame = index(b, "frame", source);
        if (b.contains("beat") && b["beat"].is_number_unsigned()) rb.beat = b["beat"].get<std::size_t>();
        for (const auto& s : b.value("sources", json::array())) rb.sources.push_back(s.get<std::string>());
        d.boundaries.push_back(std::move(rb));
    }
    d.segments.clear();
    for (const auto& s : j["segments"]) {
        ReportSegment rs;
        rs.start_s = number(s, "start_s", source) + d.offset_s;
        rs.end_s = number(s, "end_s", source) + d.offset_s;
        rs.start_frame = index(s, "start_frame", source);
        rs.end_frame = index(s, "end_frame", source);
        rs.beats = number(s, "beats", source);
        rs.label = s.value("label", std::string());
        d.segments.push_back(std::move(rs));
    }
    double end = d.segments.empty() ? 0.0 : d.segments.back().end_s;
    if (j.contains("audio") && j["audio"].is_object() && j["audio"].contains("duration_s") &&
        j["audio"]["duration_s"].is_number())
        end = std::max(end, j["audio"]["duration_s"].get<double>());
    d.duration_s = std::max(d.duration_s, end);
}

void fill_from_result(ReportData& d, const pipeline::SegmentResult& r) {
    d.offset_s = r.offset_s;
    d.method = fusion::method_name(r.method);
    const auto& g = r.music.grid;
    // The beats and tempo as the segment JSON states them.
    d.beats.clear();
    for (double t : g.beats) d.beats.push_back(cli::round_time_s(t));
    d.meter = g.meter;
    d.downbeats = g.downbeat_indices;
    d.eight_counts = g.eight_count_indices;
    if (g.tempo)
        d.bpm = cli::round_bpm(g.tempo->bpm);
    else if (g.beats.size() >= 2)
        d.bpm = 60.0 * static_cast<double>(g.beats.size() - 1) / (g.beats.back() - g.beats.front());
    d.counts = eight_count_numbers(d.beats.size(), d.eight_counts);
    d.boundaries.clear();
    for (const auto& b : r.segmentation.boundaries) {
        ReportBoundary rb;
        rb.time_s = b.audio_time_s;
        rb.frame = b.frame;
        rb.beat = b.beat;
        for (auto s : b.sources) rb.sources.emplace_back(fusion::source_name(s));
        d.boundaries.push_back(std::move(rb));
    }
    d.segments.clear();
    for (const auto& s : r.segmentation.segments)
        d.segments.push_back({s.start_s + d.offset_s, s.end_s + d.offset_s, s.start_frame, s.end_frame, s.beats, s.label});
    double end = d.segments.empty() ? 0.0 : d.segments.back().end_s;
    if (r.music.audio && r.music.source != pipeline::GridSource::Motion)
        end = std::max(end, cli::round_time_s(r.music.audio->duration_s));
    d.duration_s = std::max(d.duration_s, end);
}

std::vector<float> y_up_positions(const motion::Motion& m, const motion::BodyMap& map) {
    std::vector<float> out;
    out.reserve(static_cast<std::size_t>(m.positions.size()));
    const auto up = static_cast<int>(map.up_axis);
    // A right-handed frame with `up` as its second axis: cycle the axes so up lands on y.
    const int a0 = (up + 2) % 3, a2 = (up + 1) % 3;
    for (Eigen::Index f = 0; f < m.positions.rows(); ++f)
        for (std::size_t j = 0; j < m.joint_count(); ++j) {
            const auto c = static_cast<Eigen::Index>(3 * j);
            out.push_back(static_cast<float>(map.up_sign * m.positions(f, c + a0)));
            out.push_back(static_cast<float>(map.up_sign * m.positions(f, c + up)));
            out.push_back(static_cast<float>(m.positions(f, c + a2)));
        }
    return out;
}

void fill_from_motion(ReportData& d, const motion::Motion& m, const motion::BodyMap& map, const DetectedMotion& detected) {
    Skeleton& sk = d.skeleton;
    sk.joint_names = m.joint_names;
    sk.parents = m.parents;
    sk.fps = m.fps;
    sk.frame_count = m.frame_count();
    sk.units = map.units;
    sk.positions = y_up_positions(m, map);
    sk.view = view_axes(sk.positions, m.joint_count(), map);
    sk.sides = joint_sides(m.parents, m.joint_count(), map);

    const auto& features = detected.features;
    const double frame_s = 1.0 / m.fps;
    auto at = [&](std::size_t frame) { return d.offset_s + static_cast<double>(frame) * frame_s; };

    d.theta_dif_deg.start_s = d.offset_s;
    d.theta_dif_deg.step_s = frame_s;
    d.theta_dif_deg.values.assign(features.theta_dif_deg.data(),
                                  features.theta_dif_deg.data() + features.theta_dif_deg.size());
    d.symmetry_threshold_deg = detected.symmetry_threshold_deg;
    d.symmetric_runs.clear();
    for (const auto& r : detected.symmetry.runs)
        if (r.symmetric) d.symmetric_runs.push_back({at(r.start_frame), at(r.end_frame) + frame_s});

    FootLane left{"left", {}, {}}, right{"right", {}, {}};
    for (const auto& c : detected.candidates.contacts)
        (c.foot == motion::Side::Left ? left : right).contacts.push_back({at(c.start_frame), at(c.end_frame) + frame_s});
    for (const auto& f : detected.candidates.footsteps)
        (f.foot == motion::Side::Left ? left : right).touchdowns_s.push_back(at(f.frame));
    d.feet = {left, right};
    d.duration_s = std::max(d.duration_s, at(m.frame_count() > 0 ? m.frame_count() - 1 : 0));
}

void fill_from_audio(ReportData& d, const AudioTrack& t) {
    d.envelope = t.envelope;
    d.novelty = t.novelty;
    d.duration_s = std::max(d.duration_s, t.duration_s);
}

void fill_truth(ReportData& d, const std::vector<double>& truth_s, double tolerance_beats) {
    audio::BeatGrid grid;
    grid.beats = d.beats;
    TruthLane lane;
    lane.times_s = truth_s;
    std::sort(lane.times_s.begin(), lane.times_s.end());
    lane.tolerance_s = fusion::beat_tolerances_s(grid, lane.times_s, tolerance_beats);
    std::vector<double> predicted;
    for (const auto& b : d.boundaries) predicted.push_back(b.time_s);
    const auto score = fusion::score_boundaries(lane.times_s, predicted, lane.tolerance_s);
    const auto marks = match_boundaries(lane.times_s, predicted, lane.tolerance_s);
    lane.matched = marks.truth_matched;
    lane.predicted_matched = marks.predicted_matched;
    lane.precision = score.precision;
    lane.recall = score.recall;
    lane.f1 = score.f1;
    char label[32];
    std::snprintf(label, sizeof label, "±%g beat", tolerance_beats);
    lane.tolerance_label = label;
    d.truth = std::move(lane);
}

}  // namespace choreoseg::report

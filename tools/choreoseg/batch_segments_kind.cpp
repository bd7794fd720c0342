// SPDX-License-Identifier: GPL-3.0-or-later
// Segment-mode items: `choreoseg segment MOCAP --audio SONG [--offset S] [--bpm N]` per item.
// cmd_segment.cpp keeps its pipeline inside the command, so this is the thinnest glue over
// the same library calls (load_mocap, resolve_body_map, analyze_file, detect_candidates,
// fusion::segment, report_to_json); keep the two in step until the pipeline moves into a
// shared function.
#include <stdexcept>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/batch_bpm_check.h"
#include "choreoseg/batch_runners.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/fusion/boundary_metrics.h"
#include "choreoseg/fusion/segmenter.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/load.h"
#include "grid_json.h"
#include "segment_json.h"

namespace choreoseg::cli::batch {

namespace {

constexpr const char* kTrackerName = "choreoseg";

nlohmann::json params_json(const fusion::SegmentParams& p) {
    return {{"snap_window_beats", p.snap_window_beats},
            {"footstep_interval_tolerance_beats", p.footstep_interval_tolerance_beats},
            {"footstep_min_equal_intervals", p.footstep_min_equal_intervals},
            {"min_segment_beats", p.min_segment_beats},
            {"merge_window_beats", p.merge_window_beats},
            {"auto_offset", false}};
}

// The counts and scores a summary row takes from a segment JSON, computed the same way for a
// fresh result and a recalled one so --resume reproduces the row exactly.
void fill_from_report(const BatchItem& item, const nlohmann::json& report, double tolerance_beats, ItemResult& r) {
    r.segments = report.at("segments").size();
    if (item.truth.empty()) return;
    const auto truth = read_boundary_file(item.truth, "audio").times_s;
    std::vector<double> predicted;
    for (const auto& b : report.at("boundaries")) predicted.push_back(b.at("audio_time_s").get<double>());
    const auto grid = grid_from_json(report.at("grid"));
    if (!grid || grid->beats.size() < 2) throw InputError(item.id + ": no beat grid to set the truth tolerance");
    const auto score =
        fusion::score_boundaries(truth, predicted, fusion::beat_tolerances_s(*grid, truth, tolerance_beats));
    r.precision = score.precision;
    r.recall = score.recall;
    r.f1 = score.f1;
}

ItemResult run_segment(const BatchItem& item, const KindOptions& options, fusion::Method method) {
    require_readable_file(item.mocap);
    require_readable_file(item.audio);
    if (!item.truth.empty()) require_readable_file(item.truth);

    const auto mocap = motion::load_mocap(item.mocap);
    if (mocap.motion.frame_count() < 2)
        throw InputError(item.mocap + ": the take has " + std::to_string(mocap.motion.frame_count()) +
                         " frame(s); segmentation needs at least 2");
    motion::BodyMap map;
    try {
        map = motion::resolve_body_map(mocap.motion);
    } catch (const motion::BodyMapError& e) {
        throw InputError(item.mocap + ": " + e.what());
    }

    audio::AnalysisOptions ao;
    ao.bpm = item.bpm;
    ao.meter = item.meter;
    auto a = audio::analyze_file(item.audio, ao);
    if (a.grid.beats.size() < 2) throw InputError(item.audio + ": no beats found in the music");
    nlohmann::json grid_json = grid_to_json(a, kTrackerName);

    SegmentReport report;
    report.offset_s = item.offset_s.value_or(0.0);
    const double take_s = mocap.motion.duration_s();
    if (report.offset_s >= a.info.duration_s || report.offset_s + take_s <= 0.0)
        throw InputError(item.audio + ": offset " + std::to_string(report.offset_s) + " s puts the take (" +
                         std::to_string(take_s) + " s) outside the audio (" + std::to_string(a.info.duration_s) +
                         " s long)");
    const auto candidates = motion::detect_candidates(mocap.motion, map);
    const fusion::Timeline timeline{mocap.motion.fps, mocap.motion.frame_count(), report.offset_s};
    const auto params = method == fusion::Method::OkadaPaper ? fusion::paper_params({}) : fusion::SegmentParams{};
    try {
        report.segmentation = fusion::segment(a.grid, candidates, timeline, method, params);
    } catch (const std::invalid_argument& e) {
        throw InputError(item.mocap + ": " + e.what());
    }

    ItemResult r;
    apply_bpm_check(item, options.bpm_tolerance_pct, grid_json, r);
    report.mocap = {item.mocap, mocap.format, mocap.motion.frame_count(), mocap.motion.fps};
    report.audio = grid_json.contains("audio") ? grid_json["audio"] : nlohmann::json(nullptr);
    report.grid = std::move(grid_json);
    report.method = fusion::method_name(method);
    report.parameters = params_json(params);
    const nlohmann::json j = report_to_json(report);
    fill_from_report(item, j, options.truth_tolerance_beats, r);
    r.result_json = j.dump(2) + "\n";
    return r;
}

}  // namespace

ItemKind segments_kind(const KindOptions& options) {
    const auto method = fusion::parse_method(options.method);
    if (!method) throw std::invalid_argument("unknown method " + options.method);
    ItemKind k;
    k.result_suffix = ".segments.json";
    k.run = [options, m = *method](const BatchItem& item, const std::atomic<bool>&) {
        return run_segment(item, options, m);
    };
    k.recall = [options, m = *method](const BatchItem& item, const nlohmann::json& stored) {
        if (stored.at("method").get<std::string>() != fusion::method_name(m))
            throw std::runtime_error("result of another method");
        ItemResult r;
        recall_bpm_check(item, stored.at("grid"), r);
        fill_from_report(item, stored, options.truth_tolerance_beats, r);
        return r;
    };
    return k;
}

}  // namespace choreoseg::cli::batch

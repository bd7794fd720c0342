// SPDX-License-Identifier: GPL-3.0-or-later
// Segment-mode items: what `choreoseg segment` does for one take, on the item's columns
// (offset_s, bpm, meter; first_beat_s for a take without a soundtrack), through the same
// pipeline.
#include <filesystem>
#include <stdexcept>

#include "choreoseg/batch_bpm_check.h"
#include "choreoseg/batch_runners.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/eval/boundary_metrics.h"
#include "grid_json.h"
#include "segment_json.h"
#include "segment_clips.h"
#include "detector_params_cli.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "choreoseg/pipeline/trackers.h"
#include "json_rounding.h"

namespace choreoseg::cli::batch {

namespace {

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

ItemResult run_segment(const BatchItem& item, const KindOptions& options) {
    if (!item.truth.empty()) require_readable_file(item.truth);
    pipeline::SegmentRequest request;
    request.mocap.path = item.mocap;
    request.audio = item.audio;
    request.bpm = item.bpm;
    request.meter = item.meter ? item.meter : options.meter;
    request.mocap.fps = options.fps;
    request.mocap.joints = options.joints;
    request.tracker = pipeline::parse_tracker(options.tracker).value_or(audio::Tracker::Choreoseg);
    request.first_downbeat_s = item.first_downbeat_s;
    if (item.audio.empty()) {
        if (!item.bpm || !item.first_beat_s)
            throw InputError(item.mocap + ": no soundtrack: the item needs bpm and first_beat_s to build its grid");
        request.first_beat_s = *item.first_beat_s;
    }
    request.offset_s = item.offset_s;
    request.auto_offset = options.auto_offset;
    request.offset_range_s = options.offset_range_s;
    request.count_with_dancer = options.count_with_dancer;
    request.method = *fusion::parse_method(options.method);  // checked by segments_kind
    request.params = options.params;
    request.detectors = options.detectors;
    request.hearing = options.hearing;
    std::vector<std::string> warnings;
    request.on_warning = [&warnings](const std::string& w) { warnings.push_back(w); };
    const pipeline::SegmentResult run = pipeline::run_segmentation(request);

    ItemResult r;
    r.warnings = std::move(warnings);
    nlohmann::json j = segment_result_json(run);
    apply_bpm_check(item, options.bpm_tolerance_pct, j["grid"], r);
    fill_from_report(item, j, options.truth_tolerance_beats, r);
    if (!options.clips_dir.empty())
        write_segment_clips((std::filesystem::path(options.clips_dir) / item.id).string(), run);
    r.result_json = json_output_text(j);
    return r;
}

}  // namespace

ItemKind segments_kind(const KindOptions& options) {
    const auto method = fusion::parse_method(options.method);
    if (!method) throw std::invalid_argument("unknown method " + options.method);
    const std::string method_name = fusion::method_name(*method);
    ItemKind k;
    k.result_suffix = ".segments.json";
    k.parameters = {{"method", method_name},
                    {"auto_offset", options.auto_offset},
                    {"offset_range_s", options.offset_range_s},
                    {"count_with_dancer", options.count_with_dancer},
                    {"bpm_tolerance_pct", options.bpm_tolerance_pct},
                    {"truth_tolerance_beats", options.truth_tolerance_beats},
                    {"segment_params", segment_params_json(options.params)},
                    {"detector_params", detector_params_json(options.detectors)},
                    {"fps", options.fps ? nlohmann::json(*options.fps) : nlohmann::json(nullptr)},
                    {"joints", options.joints},
                    {"tracker", options.tracker},
                    {"tracker_params", tracker_params_json(options.hearing)},
                    {"default_meter", options.meter ? nlohmann::json(*options.meter) : nlohmann::json(nullptr)},
                    {"clips_dir", options.clips_dir}};
    k.run = [options](const BatchItem& item, const std::atomic<bool>&) { return run_segment(item, options); };
    k.recall = [options, method_name](const BatchItem& item, const nlohmann::json& stored) {
        if (stored.at("method").get<std::string>() != method_name)
            throw std::runtime_error("result of another method");
        ItemResult r;
        recall_bpm_check(item, stored.at("grid"), r);
        fill_from_report(item, stored, options.truth_tolerance_beats, r);
        return r;
    };
    return k;
}

}  // namespace choreoseg::cli::batch

// SPDX-License-Identifier: GPL-3.0-or-later
// --beats-only items: the beat grid of each song, as `choreoseg beats SONG [--check-bpm N]`.
#include "choreoseg/batch_bpm_check.h"
#include "choreoseg/batch_runners.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/pipeline/trackers.h"
#include "grid_json.h"
#include "json_rounding.h"
#include "tracker_params_cli.h"

namespace choreoseg::cli::batch {

ItemKind beats_kind(const KindOptions& options) {
    ItemKind k;
    k.result_suffix = ".beats.json";
    k.parameters = {{"bpm_tolerance_pct", options.bpm_tolerance_pct},
                    {"tracker", options.tracker},
                    {"tracker_params", tracker_params_json(options.hearing)},
                    {"default_meter", options.meter ? nlohmann::json(*options.meter) : nlohmann::json(nullptr)}};
    k.run = [options](const BatchItem& item, const std::atomic<bool>&) {
        pipeline::GridFromAudio spec{item.audio, options.hearing};
        spec.analysis.bpm = item.bpm;
        spec.analysis.meter = item.meter ? item.meter : options.meter;
        spec.analysis.tracker = pipeline::parse_tracker(options.tracker).value_or(audio::Tracker::Choreoseg);
        spec.analysis.first_downbeat_s = item.first_downbeat_s;
        pipeline::MusicGrid heard;
        try {
            heard = pipeline::grid_for(spec);
        } catch (const std::invalid_argument& e) {
            throw InputError(item.audio + ": " + e.what());
        }
        ItemResult r;
        r.warnings = heard.warnings;
        auto j = heard_grid_json(heard);
        apply_bpm_check(item, options.bpm_tolerance_pct, j, r);
        r.result_json = json_output_text(j);
        return r;
    };
    k.recall = [](const BatchItem& item, const nlohmann::json& stored) {
        ItemResult r;
        if (!stored.at("audio").is_object()) throw std::runtime_error("no audio");
        recall_bpm_check(item, stored, r);
        return r;
    };
    return k;
}

}  // namespace choreoseg::cli::batch

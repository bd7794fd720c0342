// SPDX-License-Identifier: GPL-3.0-or-later
// --beats-only items: the beat grid of each song, as `choreoseg beats SONG [--check-bpm N]`.
#include "choreoseg/audio/analyze.h"
#include "choreoseg/batch_bpm_check.h"
#include "choreoseg/batch_runners.h"
#include "choreoseg/cli_common.h"
#include "grid_json.h"
#include "json_rounding.h"

namespace choreoseg::cli::batch {

ItemKind beats_kind(const KindOptions& options) {
    ItemKind k;
    k.result_suffix = ".beats.json";
    k.parameters = {{"bpm_tolerance_pct", options.bpm_tolerance_pct},
                    {"tracker", options.tracker},
                    {"default_meter", options.meter ? nlohmann::json(*options.meter) : nlohmann::json(nullptr)}};
    k.run = [options](const BatchItem& item, const std::atomic<bool>&) {
        require_readable_file(item.audio);
        audio::AnalysisOptions ao;
        ao.bpm = item.bpm;
        ao.meter = item.meter ? item.meter : options.meter;
        ao.tracker = options.tracker == "aubio" ? audio::Tracker::Aubio : audio::Tracker::Choreoseg;
        ao.first_downbeat_s = item.first_downbeat_s;
        audio::AudioAnalysis a;
        try {
            a = audio::analyze_file(item.audio, ao);
        } catch (const std::invalid_argument& e) {
            throw InputError(item.audio + ": " + e.what());
        }
        ItemResult r;
        r.warnings = a.warnings;
        auto j = grid_to_json(a, options.tracker.c_str());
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

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_bpm_check.h"

#include <cmath>
#include <stdexcept>

#include "choreoseg/audio/bpm_check.h"
#include "grid_json.h"

namespace choreoseg::cli::batch {

namespace {
std::optional<double> tempo_of(const nlohmann::json& grid_json) {
    const auto it = grid_json.find("tempo");
    if (it == grid_json.end() || !it->is_object()) return std::nullopt;
    return it->at("bpm").get<double>();
}
// The metrical levels the grid's "tempo" lists (absent for aubio, --bpm and old results).
std::vector<audio::TempoLevel> levels_of(const nlohmann::json& grid_json) {
    std::vector<audio::TempoLevel> out;
    const auto it = grid_json.find("tempo");
    if (it == grid_json.end() || !it->is_object() || !it->contains("levels")) return out;
    for (const auto& l : it->at("levels"))
        out.push_back({l.at("bpm").get<double>(), l.at("probability").get<double>()});
    return out;
}
}  // namespace

void apply_bpm_check(const BatchItem& item, double tolerance_pct, nlohmann::json& grid_json, ItemResult& r) {
    r.tempo_bpm = tempo_of(grid_json);
    r.status = ItemStatus::Ok;
    if (!item.check_bpm) return;
    const auto check =
        audio::check_bpm(*item.check_bpm, r.tempo_bpm.value_or(0.0), tolerance_pct, levels_of(grid_json));
    grid_json["check_bpm"] = bpm_check_to_json(check);
    r.manual_bpm = check.manual_bpm;
    r.bpm_relation = audio::to_string(check.relation);
    if (!check.agrees) r.status = ItemStatus::BpmMismatch;
}

void recall_bpm_check(const BatchItem& item, const nlohmann::json& grid_json, ItemResult& r) {
    if (!grid_json.at("beats").is_array()) throw std::runtime_error("no beats");
    r.tempo_bpm = tempo_of(grid_json);
    r.status = ItemStatus::Ok;
    const auto stored = grid_json.find("check_bpm");
    const bool has_stored = stored != grid_json.end() && stored->is_object();
    if (!item.check_bpm) {
        if (has_stored) throw std::runtime_error("result checked a BPM the item no longer asks for");
        return;
    }
    if (!has_stored) throw std::runtime_error("result lacks the BPM check the item asks for");
    const double manual = stored->at("manual_bpm").get<double>();
    if (std::abs(manual - *item.check_bpm) > 1e-9) throw std::runtime_error("result checked another BPM");
    r.manual_bpm = manual;
    r.bpm_relation = stored->at("relation").get<std::string>();
    if (!stored->at("agrees").get<bool>()) r.status = ItemStatus::BpmMismatch;
}

}  // namespace choreoseg::cli::batch

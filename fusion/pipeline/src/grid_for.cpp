// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/grid_for.h"

#include <algorithm>
#include <cmath>

#include "choreoseg/pipeline/beats_json_reader.h"
#include "choreoseg/pipeline/json_document.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/trackers.h"

namespace choreoseg::pipeline {

namespace {

// Beats closer than this to from_s still count as inside the span (float noise of the
// backward extension).
constexpr double kSpanEdgeS = 1e-9;

// Drops the beats before t_s (the backward extension only had to keep the 8-count phase).
void trim_before(audio::BeatGrid& g, double t_s) {
    const auto first = static_cast<std::size_t>(
        std::lower_bound(g.beats.begin(), g.beats.end(), t_s - kSpanEdgeS) - g.beats.begin());
    if (first == 0) return;
    g.beats.erase(g.beats.begin(), g.beats.begin() + static_cast<long>(first));
    for (auto* idx : {&g.downbeat_indices, &g.eight_count_indices}) {
        std::vector<std::size_t> kept;
        for (std::size_t i : *idx)
            if (i >= first) kept.push_back(i - first);
        *idx = std::move(kept);
    }
}

MusicGrid heard(const GridFromAudio& spec) {
    require_readable_file(spec.path);
    audio::AudioAnalysis a;
    try {
        a = audio::analyze_file(spec.path, spec.analysis);
    } catch (const audio::DecodeError& e) {
        throw InputError(e.what());
    }
    MusicGrid m;
    m.source = GridSource::Audio;
    m.grid = std::move(a.grid);
    m.tracker = tracker_name(spec.analysis.tracker);
    m.audio = std::move(a.info);
    m.novelty = std::move(a.novelty);
    m.novelty_rate_hz = a.frame_rate_hz;
    m.evidence = a.evidence;
    m.envelope = std::move(a.envelope);
    m.tempo_levels = std::move(a.tempo_levels);
    m.warnings = std::move(a.warnings);
    return m;
}

MusicGrid by_hand(const GridByHand& spec) {
    const double period = 60.0 / spec.bpm;
    const double eight_count_s = 2.0 * spec.meter * period;
    const double back =
        std::ceil(std::max(0.0, spec.first_beat_s - spec.from_s) / eight_count_s) * eight_count_s;
    audio::ManualGridSpec manual;
    manual.bpm = spec.bpm;
    manual.meter = spec.meter;
    manual.first_beat_s = spec.first_beat_s - back;
    manual.first_downbeat_s = spec.first_downbeat_s.value_or(spec.first_beat_s);
    manual.end_s = spec.to_s;
    MusicGrid m;
    m.source = GridSource::Hand;
    try {
        m.grid = audio::make_manual_grid(manual);
    } catch (const std::invalid_argument& e) {
        throw UsageError("--bpm", e.what());
    }
    trim_before(m.grid, spec.from_s);
    m.tracker = "manual";
    return m;
}

MusicGrid from_file(const GridFromFile& spec) {
    const nlohmann::json j = read_json_document(spec.path);
    auto grid = grid_from_json(j);
    if (!grid)
        throw InputError(spec.path + ": not a beats JSON: needs increasing \"beats\" (and downbeats, eight_counts)");
    if (grid->beats.size() < 2) throw InputError(spec.path + ": no beats in the grid");
    MusicGrid m;
    m.source = GridSource::File;
    m.grid = std::move(*grid);
    if (spec.first_downbeat_s) audio::pin_eight_count(m.grid, *spec.first_downbeat_s);
    if (j.contains("tracker") && j["tracker"].is_string()) m.tracker = j["tracker"].get<std::string>();
    m.audio = audio_info_from_json(j);
    return m;
}

MusicGrid from_motion(const GridFromMotion& spec) {
    MusicGrid m;
    m.source = GridSource::Motion;
    auto seen = motion::motion_beat_grid(*spec.motion, *spec.body_map, *spec.features, spec.params);
    if (spec.first_downbeat_s && !seen.grid.empty()) audio::pin_eight_count(seen.grid, *spec.first_downbeat_s);
    m.grid = seen.grid;
    m.tracker = "motion";
    m.motion = std::move(seen);
    return m;
}

}  // namespace

MusicGrid grid_for(const GridSpec& spec) {
    if (const auto* a = std::get_if<GridFromAudio>(&spec)) return heard(*a);
    if (const auto* h = std::get_if<GridByHand>(&spec)) return by_hand(*h);
    if (const auto* f = std::get_if<GridFromFile>(&spec)) return from_file(*f);
    return from_motion(std::get<GridFromMotion>(spec));
}

}  // namespace choreoseg::pipeline

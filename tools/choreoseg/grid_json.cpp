// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/grid_json.h"

#include <cmath>
#include <cstdio>

#include "json_rounding.h"
#include "motion_grid_json.h"

namespace choreoseg::cli {

namespace {
nlohmann::json times(const std::vector<double>& ts) {
    auto arr = nlohmann::json::array();
    for (double t : ts) arr.push_back(round_time_s(t));
    return arr;
}

std::string fmt_time(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", t);
    return buf;
}
}  // namespace

nlohmann::json heard_grid_json(const pipeline::MusicGrid& m) {
    nlohmann::json j;
    if (m.audio)
        j["audio"] = {{"path", m.audio->path},
                      {"sample_rate", m.audio->sample_rate},
                      {"channels", m.audio->channels},
                      {"duration_s", round_time_s(m.audio->duration_s)}};
    const auto& g = m.grid;
    if (g.tempo)
        j["tempo"] = {{"bpm", round_bpm(g.tempo->bpm)}, {"confidence", round_other(g.tempo->confidence)}};
    else
        j["tempo"] = nullptr;
    if (g.tempo && !m.tempo_levels.empty()) {
        auto& levels = j["tempo"]["levels"] = nlohmann::json::array();
        for (const auto& l : m.tempo_levels)
            levels.push_back({{"bpm", round_bpm(l.bpm)}, {"probability", round_other(l.probability)}});
    }
    j["meter"] = g.meter;
    j["beats"] = times(g.beats);
    j["downbeats"] = times(g.downbeat_times());
    j["eight_counts"] = times(g.eight_count_times());
    if (!m.tracker.empty()) j["tracker"] = m.tracker;
    return j;
}

nlohmann::json manual_grid_json(const audio::BeatGrid& g) {
    nlohmann::json j;
    j["tempo"] = g.tempo ? nlohmann::json{{"bpm", g.tempo->bpm}, {"confidence", g.tempo->confidence}}
                         : nlohmann::json(nullptr);
    j["meter"] = g.meter;
    j["beats"] = g.beats;
    j["downbeats"] = g.downbeat_times();
    j["eight_counts"] = g.eight_count_times();
    j["tracker"] = "manual";
    return j;
}

nlohmann::json music_grid_json(const pipeline::MusicGrid& m, const pipeline::TakeDescription& take, double shift_s) {
    switch (m.source) {
        case pipeline::GridSource::Hand: return manual_grid_json(m.grid);
        case pipeline::GridSource::Motion: return motion_grid_to_json(*m.motion, take, shift_s);
        case pipeline::GridSource::Audio:
        case pipeline::GridSource::File: break;
    }
    return heard_grid_json(m);
}

nlohmann::json bpm_check_to_json(const audio::BpmCheck& c) {
    nlohmann::json j;
    j["manual_bpm"] = c.manual_bpm;
    if (c.estimated_bpm > 0) {
        j["estimated_bpm"] = round_bpm(c.estimated_bpm);
        j["ratio"] = round_other(c.ratio);
    } else {
        j["estimated_bpm"] = nullptr;
        j["ratio"] = nullptr;
    }
    j["relation"] = audio::to_string(c.relation);
    j["agrees"] = c.agrees;
    return j;
}

std::string grid_to_beats_text(const audio::BeatGrid& g) {
    std::string out;
    const auto pos = g.bar_positions();
    for (std::size_t i = 0; i < g.beats.size(); ++i)
        out += fmt_time(g.beats[i]) + "\t" + std::to_string(pos[i]) + "\n";
    return out;
}

std::string grid_to_labels_text(const audio::BeatGrid& g) {
    std::string out;
    const long cycle = 2L * g.meter;
    // Count from the first 8-count start (or the first downbeat, or the first beat);
    // earlier beats count back from it.
    long origin = 0;
    if (!g.eight_count_indices.empty())
        origin = static_cast<long>(g.eight_count_indices.front());
    else if (!g.downbeat_indices.empty())
        origin = static_cast<long>(g.downbeat_indices.front());
    for (std::size_t i = 0; i < g.beats.size(); ++i) {
        const long k = ((static_cast<long>(i) - origin) % cycle + cycle) % cycle + 1;
        const std::string t = fmt_time(g.beats[i]);
        out += t + "\t" + t + "\t" + std::to_string(k) + "\n";
    }
    return out;
}

}  // namespace choreoseg::cli

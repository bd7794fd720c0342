// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/music_truth.h"

#include <cmath>
#include <cstdio>

namespace choreoseg::gen {

double round_us(double t_s) { return std::round(t_s * 1e6) / 1e6; }

std::string beats_file_text(const audio::BeatGrid& grid) {
    std::string out;
    const std::vector<int> pos = grid.bar_positions();
    char line[64];
    for (std::size_t i = 0; i < grid.beats.size(); ++i) {
        std::snprintf(line, sizeof line, "%.6f\t%d\n", grid.beats[i], pos[i]);
        out += line;
    }
    return out;
}

namespace {
nlohmann::json rounded(const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double t : v) a.push_back(round_us(t));
    return a;
}

nlohmann::json spec_json(const MusicSpec& s) {
    nlohmann::json j{{"pattern", drum_pattern_name(s.pattern)},
                     {"swing", s.swing},
                     {"pickup_beats", s.pickup_beats},
                     {"eight_count_phase", s.eight_count_phase},
                     {"downbeat_accent", s.downbeat_accent},
                     {"phrase_accent", s.phrase_accent},
                     {"bass", s.bass},
                     {"chord_pad", s.chord_pad},
                     {"seed", s.seed}};
    j["snr_db"] = s.snr_db ? nlohmann::json(*s.snr_db) : nlohmann::json(nullptr);
    return j;
}
}  // namespace

nlohmann::json truth_json(const MusicTruth& t, const std::string& audio_path) {
    nlohmann::json j;
    j["audio"] = {{"path", audio_path},
                  {"sample_rate", t.sample_rate},
                  {"channels", t.channels},
                  {"duration_s", round_us(t.duration_s)}};
    const bool has_beats = !t.grid.beats.empty();
    j["has_beats"] = has_beats;
    if (has_beats && t.grid.tempo) {
        j["tempo"] = {{"bpm", std::round(t.grid.tempo->bpm * 1e6) / 1e6}, {"confidence", 1.0}};
    } else {
        j["tempo"] = nullptr;
    }
    j["meter"] = t.grid.meter;  // an int even without beats, as `choreoseg beats` writes it
    j["beats"] = rounded(t.grid.beats);
    j["downbeats"] = rounded(t.grid.downbeat_times());
    j["eight_counts"] = rounded(t.grid.eight_count_times());
    j["first_beat_s"] =
        t.first_beat_s ? nlohmann::json(round_us(*t.first_beat_s)) : nlohmann::json(nullptr);
    if (t.tempo) {
        j["tempo_curve"] = {{"kind", tempo_kind_name(t.tempo->kind)},
                            {"bpm", t.tempo->bpm},
                            {"bpm_end", t.tempo->bpm_end},
                            {"change_start_s", t.tempo->change_start_s},
                            {"change_end_s", t.tempo->change_end_s}};
    } else {
        j["tempo_curve"] = nullptr;
    }
    j["phrase_accent"] = t.spec ? t.spec->phrase_accent : false;
    j["description"] = t.description;
    j["spec"] = t.spec ? spec_json(*t.spec) : nlohmann::json(nullptr);
    j["tracker"] = "truth";
    return j;
}

}  // namespace choreoseg::gen

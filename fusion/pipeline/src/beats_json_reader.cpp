// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/beats_json_reader.h"

#include <cmath>
#include <exception>
#include <vector>

namespace choreoseg::pipeline {

namespace {
using nlohmann::json;

// A beat matches a listed downbeat or 8-count within this: the files write times to 0.1 ms.
constexpr double kMatchToleranceS = 1e-3;

std::vector<double> numbers(const json& a) {
    std::vector<double> out;
    if (!a.is_array()) return out;
    for (const auto& x : a) {
        if (x.is_number())
            out.push_back(x.get<double>());
        else if (x.is_object() && x.contains("time_s") && x["time_s"].is_number())
            out.push_back(x["time_s"].get<double>());
    }
    return out;
}

// Index of each time of `subset` in `beats` (the nearest within kMatchToleranceS).
std::vector<std::size_t> indices_of(const std::vector<double>& beats, const std::vector<double>& subset) {
    std::vector<std::size_t> out;
    for (double t : subset) {
        for (std::size_t i = 0; i < beats.size(); ++i)
            if (std::fabs(beats[i] - t) < kMatchToleranceS) {
                if (out.empty() || out.back() < i) out.push_back(i);
                break;
            }
    }
    return out;
}
}  // namespace

std::optional<audio::BeatGrid> grid_from_json(const json& j) {
    if (!j.is_object() || !j.contains("beats")) return std::nullopt;
    audio::BeatGrid g;
    g.beats = numbers(j["beats"]);
    if (j.contains("meter") && j["meter"].is_number_integer()) g.meter = j["meter"].get<int>();
    if (j.contains("tempo") && j["tempo"].is_object() && j["tempo"].contains("bpm"))
        g.tempo = audio::Tempo{j["tempo"].value("bpm", 0.0), j["tempo"].value("confidence", 0.0)};
    if (j.contains("downbeats")) g.downbeat_indices = indices_of(g.beats, numbers(j["downbeats"]));
    if (j.contains("eight_counts")) g.eight_count_indices = indices_of(g.beats, numbers(j["eight_counts"]));
    try {
        g.validate();
    } catch (const std::exception&) {
        return std::nullopt;
    }
    return g;
}

std::optional<audio::AudioInfo> audio_info_from_json(const json& j) {
    if (!j.is_object() || !j.contains("audio") || !j["audio"].is_object()) return std::nullopt;
    const json& a = j["audio"];
    audio::AudioInfo info;
    if (a.contains("path") && a["path"].is_string()) info.path = a["path"].get<std::string>();
    if (a.contains("sample_rate") && a["sample_rate"].is_number_integer()) info.sample_rate = a["sample_rate"].get<int>();
    if (a.contains("channels") && a["channels"].is_number_integer()) info.channels = a["channels"].get<int>();
    if (a.contains("duration_s") && a["duration_s"].is_number()) info.duration_s = a["duration_s"].get<double>();
    return info;
}

}  // namespace choreoseg::pipeline

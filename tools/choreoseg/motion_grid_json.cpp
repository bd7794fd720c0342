// SPDX-License-Identifier: GPL-3.0-or-later
#include "motion_grid_json.h"

#include <cmath>

#include "json_rounding.h"

namespace choreoseg::cli {

namespace {
nlohmann::json shifted_times(const std::vector<double>& ts, double shift) {
    auto arr = nlohmann::json::array();
    for (double t : ts) arr.push_back(round_time_s(t + shift));
    return arr;
}
}  // namespace

nlohmann::json motion_grid_to_json(const motion::MotionGrid& m, const pipeline::TakeDescription& mocap, double shift) {
    nlohmann::json j;
    j["mocap"] = {{"path", mocap.path},
                  {"format", mocap.format},
                  {"frames", mocap.frames},
                  {"fps", mocap.fps},
                  {"danced_s", {round_time_s(m.active_start_s), round_time_s(m.active_end_s)}}};
    if (!mocap.fps_source.empty()) j["mocap"]["fps_source"] = mocap.fps_source;
    if (!mocap.config.empty()) j["mocap"]["config"] = mocap.config;
    const auto& g = m.grid;
    if (g.tempo)
        j["tempo"] = {{"bpm", std::round(g.tempo->bpm * 100) / 100},
                      {"confidence", std::round(g.tempo->confidence * 1000) / 1000}};
    else
        j["tempo"] = nullptr;
    j["meter"] = g.meter;
    j["meter_confidence"] = std::round(m.meter_confidence * 1000) / 1000;
    j["beats"] = shifted_times(g.beats, shift);
    j["downbeats"] = shifted_times(g.downbeat_times(), shift);
    j["eight_counts"] = shifted_times(g.eight_count_times(), shift);
    j["tracker"] = "motion";
    if (g.tempo && g.meter != 3)  // which rule put count one, and the bar-line evidence of the figures
        j["count_one"] = {{"rule", m.count_one_from_repetition ? "repetition" : "start"},
                          {"repetition_z", std::round(m.count_one_repetition_z * 100) / 100}};
    if (!g.tempo) j["no_beat_reason"] = m.no_beat_reason;
    return j;
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
#include "text_format.h"

#include <unistd.h>

#include <cstdio>
#include <map>

namespace choreoseg::cli {

namespace {

using nlohmann::json;

std::string printf_text(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// A field shown as text whatever its JSON type ("?" when absent).
std::string field(const json& j, const char* key) {
    if (!j.contains(key)) return "?";
    const json& v = j[key];
    return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string seconds(const json& v) { return v.is_number() ? printf_text("%.3f", v.get<double>()) : "-"; }

std::string tempo_line(const json& grid) {
    std::string line = "tempo   ";
    const json& tempo = grid.contains("tempo") ? grid["tempo"] : json(nullptr);
    if (tempo.is_object() && tempo.contains("bpm") && tempo["bpm"].is_number())
        line += printf_text("%.2f BPM", tempo["bpm"].get<double>());
    else
        line += "none heard";
    line += ", meter " + (grid.contains("meter") && grid["meter"].is_number() ? grid["meter"].dump() : std::string("?"));
    if (grid.contains("tracker") && grid["tracker"].is_string())
        line += " (" + grid["tracker"].get<std::string>() + (grid["tracker"] == "manual" ? ", built by hand" : "") + ")";
    return line + "\n";
}

std::string beats_line(const json& grid) {
    const json& beats = grid.contains("beats") ? grid["beats"] : json::array();
    if (!beats.is_array() || beats.empty()) return "beats   none\n";
    return "beats   " + std::to_string(beats.size()) + " from " + seconds(beats.front()) + " s to " +
           seconds(beats.back()) + " s, " + std::to_string(grid.value("eight_counts", json::array()).size()) +
           " eight-counts\n";
}

// Pads to `width` characters (all ASCII here) so the table's columns line up.
std::string pad(std::string s, std::size_t width) {
    if (s.size() < width) s.insert(0, width - s.size(), ' ');
    return s;
}

}  // namespace

std::string grid_text(const json& grid) {
    std::string out;
    if (grid.contains("audio") && grid["audio"].is_object())
        out += "song    " + field(grid["audio"], "path") + " (" +
               seconds(grid["audio"].value("duration_s", json(nullptr))) + " s)\n";
    if (grid.contains("mocap") && grid["mocap"].is_object())
        out += "take    " + field(grid["mocap"], "path") + "\n";
    return out + tempo_line(grid) + beats_line(grid);
}

std::string segments_text(const json& report) {
    std::string out;
    const json& mocap = report.at("mocap");
    out += "take    " + field(mocap, "path") + " (" + field(mocap, "format") + ", " +
           std::to_string(mocap.value("frames", 0)) + " frames at " +
           printf_text("%g", mocap.value("fps", 0.0)) + " fps)\n";
    out += tempo_line(report.at("grid"));
    out += "method  " + field(report, "method") + ", offset " +
           seconds(report.value("offset_s", json(0.0))) + " s\n";
    // Why each segment starts where it does: the cues of the boundary at its first frame.
    std::map<long long, std::string> why;
    for (const auto& b : report.value("boundaries", json::array())) {
        std::string cues;
        for (const auto& s : b.value("sources", json::array())) {
            if (!cues.empty()) cues += "+";
            cues += s.get<std::string>();
        }
        why[b.value("frame", -1LL)] = cues;
    }
    const json& segments = report.value("segments", json::array());
    out += std::to_string(segments.size()) + " segments (times on the take's clock, s)\n";
    out += "    #    start      end   beats  why\n";
    std::size_t i = 0;
    for (const auto& s : segments) {
        const auto it = why.find(s.value("start_frame", -1LL));
        out += pad(std::to_string(i++), 5) + pad(seconds(s.value("start_s", json(nullptr))), 9) +
               pad(seconds(s.value("end_s", json(nullptr))), 9) +
               pad(printf_text("%.2f", s.value("beats", 0.0)), 8) + "  " +
               (it == why.end() || it->second.empty() ? std::string("start of take") : it->second) + "\n";
    }
    return out;
}

std::string inspect_text(const json& in) {
    std::string out;
    out += "file    " + field(in, "file") + " (" + field(in, "format") + ")\n";
    out += "frames  " + std::to_string(in.value("frames", 0)) + " at " + printf_text("%g", in.value("fps", 0.0)) +
           " fps, " + seconds(in.value("duration_s", json(nullptr))) + " s\n";
    out += "joints  " + std::to_string(in.value("joint_count", 0)) + ", up " + field(in, "up_axis") +
           ", units " + field(in, "units") + ", height " +
           printf_text("%g", in.value("height", 0.0)) + "\n";
    out += "body    " + std::to_string(in.contains("body_map") ? in["body_map"].size() : 0) + " roles mapped\n";
    if (in.contains("detectors")) {
        const json& d = in["detectors"];
        const auto count = [&](const char* a, const char* b) -> std::size_t {
            return d.contains(a) && d[a].contains(b) && d[a][b].is_array() ? d[a][b].size() : 0;
        };
        out += "cues    " + std::to_string(count("symmetry", "candidates")) + " symmetry, " +
               std::to_string(count("footsteps", "candidates")) + " footsteps, " +
               std::to_string(count("motion_beats", "candidates")) + " motion beats\n";
    }
    for (const auto& w : in.value("warnings", json::array()))
        out += "warning " + (w.is_string() ? w.get<std::string>() : w.dump()) + "\n";
    return out;
}

bool writes_to_terminal(const std::string& output_path) {
    return (output_path.empty() || output_path == "-") && ::isatty(STDOUT_FILENO) == 1;
}

std::string default_format(const std::string& output_path) {
    return writes_to_terminal(output_path) ? "text" : "json";
}

}  // namespace choreoseg::cli

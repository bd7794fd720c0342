// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/load.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/dwm_json_reader.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

std::string lower_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

MocapFormat sniff(const std::string& path, const std::string& text) {
    const std::string ext = lower_extension(path);
    if (ext == "bvh") return MocapFormat::Bvh;
    if (ext == "json") return MocapFormat::DwmJson;
    std::size_t i = 0;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i < text.size() && text[i] == '{') return MocapFormat::DwmJson;
    if (text.compare(i, 9, "HIERARCHY") == 0) return MocapFormat::Bvh;
    throw ParseError(path, "unknown mocap format: expected a BVH file (HIERARCHY ...) or Dance-with-Melody JSON; "
                           "choose one with --mocap-format bvh|dwm-json");
}

}  // namespace

std::optional<MocapFormat> parse_mocap_format(const std::string& name) {
    if (name == "auto") return MocapFormat::Auto;
    if (name == "bvh") return MocapFormat::Bvh;
    if (name == "dwm-json") return MocapFormat::DwmJson;
    return std::nullopt;
}

LoadedMocap load_mocap(const std::string& path, MocapFormat format, std::optional<double> fps_override) {
    if (fps_override && !(std::isfinite(*fps_override) && *fps_override > 0.0))
        throw ParseError(path, "--fps must be a positive number");
    const std::string text = read_text_file(path);
    if (format == MocapFormat::Auto) format = sniff(path, text);
    LoadedMocap out;
    out.path = path;
    if (format == MocapFormat::Bvh) {
        out.bvh = parse_bvh(text, path);
        if (fps_override) out.bvh->frame_time_s = 1.0 / *fps_override;
        out.motion = forward_kinematics(*out.bvh);
        out.format = "bvh";
    } else {
        out.motion = parse_dwm_json(text, path, fps_override.value_or(kDwmDefaultFps));
        out.format = "dwm-json";
        out.dwm_config = read_dwm_config_beside(path);
        if (out.dwm_config && !fps_override && out.motion.frame_count() > 0) {
            out.motion.fps = out.dwm_config->span_fps(out.motion.frame_count());
            out.fps_source = "config.json";
        }
    }
    if (fps_override) out.fps_source = "--fps";
    return out;
}

}  // namespace choreoseg::motion

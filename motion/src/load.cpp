// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/load.h"

#include <cmath>

#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/motion/parse_error.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

const MocapReader& sniff(const std::string& path) {
    if (const MocapReader* r = mocap_reader_for_extension(path)) return *r;
    const std::string head = read_file_head(path, kMocapSniffBytes);
    for (const MocapReader& r : mocap_readers())
        if (r.sniff(head)) return r;
    std::string names;
    for (const MocapReader& r : mocap_readers()) names += (names.empty() ? "" : "|") + r.name;
    throw ParseError(path, "unknown mocap format: expected " + mocap_format_descriptions() +
                               "; choose one with --mocap-format " + names);
}

}  // namespace

LoadedMocap load_mocap(const std::string& path, std::string_view format, std::optional<double> fps_override) {
    if (fps_override && !(std::isfinite(*fps_override) && *fps_override > 0.0))
        throw ParseError(path, "--fps must be a positive number");
    const MocapReader* reader = format == kAutoMocapFormat ? &sniff(path) : find_mocap_reader(format);
    if (!reader) throw ParseError(path, "unknown mocap format '" + std::string(format) + "'");
    LoadedMocap out = reader->read(path, fps_override);
    out.path = path;
    out.format = reader->name;
    if (out.format == "dwm-json") {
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

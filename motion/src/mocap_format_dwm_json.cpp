// SPDX-License-Identifier: GPL-3.0-or-later
// The Dance-with-Melody skeletons.json entry of the mocap reader table.
#include <cctype>

#include "choreoseg/motion/dwm_json_reader.h"
#include "choreoseg/motion/mocap_formats.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

bool looks_like_json_object(std::string_view head) {
    std::size_t i = head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    return i < head.size() && head[i] == '{';
}

LoadedMocap read_dwm_take(const std::string& path, std::optional<double> fps_override) {
    LoadedMocap out;
    out.motion = parse_dwm_json(read_text_file(path), path, fps_override.value_or(kDwmDefaultFps));
    return out;
}

}  // namespace

MocapReader dwm_json_mocap_reader() {
    return {"dwm-json", "Dance-with-Melody JSON", {"json"}, false, looks_like_json_object,
            read_dwm_take};
}

}  // namespace choreoseg::motion

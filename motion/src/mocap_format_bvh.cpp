// SPDX-License-Identifier: GPL-3.0-or-later
// The BVH entry of the mocap reader table.
#include <cctype>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "choreoseg/motion/mocap_formats.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

bool looks_like_bvh(std::string_view head) {
    std::size_t i = head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
    return head.substr(i).starts_with("HIERARCHY");
}

LoadedMocap read_bvh_take(const std::string& path, std::optional<double> fps_override) {
    LoadedMocap out;
    out.bvh = parse_bvh(read_text_file(path), path);
    if (fps_override) out.bvh->frame_time_s = 1.0 / *fps_override;
    out.motion = forward_kinematics(*out.bvh);
    return out;
}

}  // namespace

MocapReader bvh_mocap_reader() {
    return {"bvh", "BVH", {"bvh"}, true, looks_like_bvh, read_bvh_take};
}

}  // namespace choreoseg::motion

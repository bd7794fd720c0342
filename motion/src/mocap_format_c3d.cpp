// SPDX-License-Identifier: GPL-3.0-or-later
// The C3D entry of the mocap reader table.
#include "choreoseg/motion/c3d_reader.h"
#include "choreoseg/motion/mocap_formats.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

LoadedMocap read_c3d_take(const std::string& path, std::optional<double> fps_override) {
    LoadedMocap out;
    // The file's bytes are freed once parsed and the positions moved, not copied: at peak
    // the reader holds the file and the positions (3x the file at most), as docs/limits.md says.
    out.motion = c3d_motion(parse_c3d(read_binary_file(path), path), out.gap_frames);
    if (fps_override) out.motion.fps = *fps_override;
    return out;
}

}  // namespace

MocapReader c3d_mocap_reader() { return {"c3d", "C3D", {"c3d"}, true, looks_like_c3d, read_c3d_take}; }

}  // namespace choreoseg::motion

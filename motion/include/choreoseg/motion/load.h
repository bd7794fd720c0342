// SPDX-License-Identifier: GPL-3.0-or-later
// One entry point for every mocap format the tool reads (the formats: mocap_formats.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/dwm_config.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

// The --mocap-format value that picks the format from the file.
inline constexpr std::string_view kAutoMocapFormat = "auto";

struct LoadedMocap {
    Motion motion;
    std::optional<BvhDocument> bvh;  // the raw document when the input was BVH
    std::string format;              // the reader's name: "bvh", "dwm-json", "c3d"
    std::string path;
    // Per joint, how many frames the file had no position for (marker gaps, filled by the
    // reader); empty for formats that cannot have gaps.
    std::vector<std::size_t> gap_frames;
    // Where motion.fps came from: "file" (BVH Frame Time, C3D POINT:RATE, or the
    // Dance-with-Melody 25 fps default), "--fps" (the caller's override) or "config.json" (the
    // span of a Dance-with-Melody config.json beside the skeletons, which also gives the take's
    // offset).
    std::string fps_source = "file";
    std::optional<DwmConfig> dwm_config;
};

// `format` is a reader's name or "auto", which picks by extension (.bvh, .json, .c3d), then
// by content (a leading "HIERARCHY", '{', or a C3D header). fps_override replaces the file's
// frame rate (BVH Frame Time, the 25 fps Dance-with-Melody default, C3D POINT:RATE). A
// Dance-with-Melody take with a config.json beside it runs on that config's clock unless
// fps_override says otherwise. Throws ParseError naming the file (and line, where one applies;
// config.json when that is the broken one), also for an unknown format name.
LoadedMocap load_mocap(const std::string& path, std::string_view format = kAutoMocapFormat,
                       std::optional<double> fps_override = {});

}  // namespace choreoseg::motion

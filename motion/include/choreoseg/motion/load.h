// SPDX-License-Identifier: GPL-3.0-or-later
// One entry point for every mocap format the tool reads.
#pragma once

#include <optional>
#include <string>

#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/dwm_config.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

enum class MocapFormat { Auto, Bvh, DwmJson };

// "bvh" -> Bvh, "dwm-json" -> DwmJson, "auto" -> Auto; nullopt otherwise.
std::optional<MocapFormat> parse_mocap_format(const std::string& name);

struct LoadedMocap {
    Motion motion;
    std::optional<BvhDocument> bvh;  // the raw document when the input was BVH
    std::string format;              // "bvh" | "dwm-json"
    std::string path;
    // Where motion.fps came from: "file" (BVH Frame Time, or the Dance-with-Melody 25 fps
    // default), "--fps" (the caller's override) or "config.json" (the span of a Dance-with-
    // Melody config.json beside the skeletons, which also gives the take's offset).
    std::string fps_source = "file";
    std::optional<DwmConfig> dwm_config;
};

// Auto picks by extension (.bvh, .json), then by content (a leading "HIERARCHY" or '{').
// fps_override replaces the file's frame rate (BVH Frame Time, or the 25 fps Dance-with-Melody
// default). A Dance-with-Melody take with a config.json beside it runs on that config's clock
// unless fps_override says otherwise. Throws ParseError naming the file (and line, where one
// applies; config.json when that is the broken one).
LoadedMocap load_mocap(const std::string& path, MocapFormat format = MocapFormat::Auto,
                       std::optional<double> fps_override = {});

}  // namespace choreoseg::motion

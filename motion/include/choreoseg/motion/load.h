// SPDX-License-Identifier: GPL-3.0-or-later
// One entry point for every mocap format the tool reads.
#pragma once

#include <optional>
#include <string>

#include "choreoseg/motion/bvh_document.h"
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
};

// Auto picks by extension (.bvh, .json), then by content (a leading "HIERARCHY" or '{').
// fps_override replaces the file's frame rate (BVH Frame Time, or the 25 fps Dance-with-Melody
// default). Throws ParseError naming the file (and line, where one applies).
LoadedMocap load_mocap(const std::string& path, MocapFormat format = MocapFormat::Auto,
                       std::optional<double> fps_override = {});

}  // namespace choreoseg::motion

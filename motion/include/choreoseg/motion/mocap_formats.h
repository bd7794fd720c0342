// SPDX-License-Identifier: GPL-3.0-or-later
// The table of mocap readers: one entry per format. Loading, the --mocap-format values and
// their help text, batch pairing and `inspect` all take their lists from it, so adding a
// format is its reader's file plus one line in mocap_formats.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "choreoseg/motion/load.h"

namespace choreoseg::motion {

struct MocapReader {
    std::string name;                     // --mocap-format value and LoadedMocap::format: "bvh"
    std::string description;              // for help and errors: "BVH"
    std::vector<std::string> extensions;  // lower case, without the dot: {"bvh"}
    // Whether batch counts files with these extensions as takes when pairing a directory by
    // stem. False for Dance-with-Melody: its takes are named skeletons.json (never the song's
    // stem), and .json files in a batch folder are as often truth or results.
    bool pairs_by_stem = true;
    // True when the first bytes of a file (at most kMocapSniffBytes) look like this format.
    bool (*sniff)(std::string_view head) = nullptr;
    // Reads the file; fps_override (already checked positive) replaces the file's rate.
    // Throws ParseError naming the file. Fills everything but LoadedMocap::format and path.
    LoadedMocap (*read)(const std::string& path, std::optional<double> fps_override) = nullptr;
};

// How much of a file the sniffers see: one C3D header block.
inline constexpr std::size_t kMocapSniffBytes = 512;

// Every format, in sniffing order.
const std::vector<MocapReader>& mocap_readers();

// The reader called `name`, or nullptr.
const MocapReader* find_mocap_reader(std::string_view name);

// The reader for a file name's extension (case-insensitive), or nullptr.
const MocapReader* mocap_reader_for_extension(const std::string& path);

// "auto" and every reader's name: the allowed values of --mocap-format.
std::vector<std::string> mocap_format_choices();

// One line for --mocap-format's help: "auto (by extension, then content), bvh (BVH), ...".
std::string mocap_format_help();

// "BVH, Dance-with-Melody JSON, C3D": what a mocap argument accepts, for help text.
std::string mocap_format_descriptions();

// Extensions (with the dot, lower case) batch pairs with audio by stem: {".bvh", ".c3d"}.
std::vector<std::string> batch_mocap_extensions();

}  // namespace choreoseg::motion

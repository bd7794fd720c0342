// SPDX-License-Identifier: GPL-3.0-or-later
// The library `choreoseg synth` composes from: a folder of `choreoseg segment` JSON outputs
// beside their BVH files, or a manifest listing them.
#pragma once

#include <string>
#include <vector>

#include "choreoseg/synth/primitive_library.h"

namespace choreoseg::cli {

// LIB a folder: every *.json in it that is a `segment` output (one with "mocap" and
// "segments"; other JSON, e.g. a plan, is skipped), in name order. LIB a file: a manifest,
// one take per line, `SEGMENT_JSON` or `SEGMENT_JSON,BVH` (comma or tab), paths relative
// to the manifest, '#' comments. Each take's BVH is, in this order: the manifest's, the
// file named by the JSON's mocap.path beside the JSON, mocap.path itself, JSON-stem.bvh
// beside it. Throws InputError naming the file (and line) for anything unreadable.
std::vector<fusion::LibraryDance> read_library(const std::string& lib);

// One `segment` JSON and its BVH.
fusion::LibraryDance read_library_dance(const std::string& segments_json, const std::string& bvh_path = "");

}  // namespace choreoseg::cli

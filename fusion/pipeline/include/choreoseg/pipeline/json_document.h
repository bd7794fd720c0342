// SPDX-License-Identifier: GPL-3.0-or-later
// One reader for the JSON documents the commands take (beats grids, segment results, synth
// libraries): bounded like every other reader (docs/limits.md), with errors that name the
// file and line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace choreoseg::pipeline {

// Throws InputError "PATH: ..." for a missing or unreadable file or one over
// input_limits().max_json_document_bytes, and "PATH:LINE: ..." for JSON nested deeper than
// input_limits().max_json_depth or not JSON at all.
nlohmann::json read_json_document(const std::string& path);

}  // namespace choreoseg::pipeline

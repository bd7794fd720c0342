// SPDX-License-Identifier: GPL-3.0-or-later
// Whole-file reading shared by the mocap readers (BVH, JSON, C3D).
#pragma once

#include <cstddef>
#include <string>

namespace choreoseg::motion {

// The file's bytes; throws ParseError "PATH: reason" when it cannot be read.
std::string read_text_file(const std::string& path);
// The same size limit, no line limit: for binary formats (C3D).
std::string read_binary_file(const std::string& path);
// What both call: `text` applies the line limit to files that do not look like JSON.
std::string read_mocap_file(const std::string& path, bool text);
// Up to max_bytes from the start of the file, for telling formats apart by content.
std::string read_file_head(const std::string& path, std::size_t max_bytes);

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
// Whole-file reading shared by the text readers (BVH, JSON).
#pragma once

#include <string>

namespace choreoseg::motion {

// The file's bytes; throws ParseError "PATH: reason" when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace choreoseg::motion

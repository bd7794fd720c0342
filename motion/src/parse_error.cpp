// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

ParseError::ParseError(const std::string& path, std::size_t line, const std::string& problem)
    : std::runtime_error(path + ":" + std::to_string(line) + ": " + problem), path_(path), line_(line) {}

ParseError::ParseError(const std::string& path, const std::string& problem)
    : std::runtime_error(path + ": " + problem), path_(path) {}

}  // namespace choreoseg::motion

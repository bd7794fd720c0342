// SPDX-License-Identifier: GPL-3.0-or-later
// The one error type every mocap reader throws for input it cannot use.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace choreoseg::motion {

// what() is one line: "PATH:LINE: problem" (or "PATH: problem" when no line applies,
// e.g. a file that cannot be opened). The CLI maps it to exit code 1.
class ParseError : public std::runtime_error {
public:
    ParseError(const std::string& path, std::size_t line, const std::string& problem);
    ParseError(const std::string& path, const std::string& problem);

    const std::string& path() const { return path_; }
    std::size_t line() const { return line_; }  // 1-based; 0 when the error has no line

private:
    std::string path_;
    std::size_t line_ = 0;
};

}  // namespace choreoseg::motion

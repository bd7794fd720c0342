// SPDX-License-Identifier: GPL-3.0-or-later
// What the pipeline throws: an input it cannot process (exit code 1 at the command line) or a
// request that contradicts itself (exit code 2). what() is one line either way.
#pragma once

#include <stdexcept>
#include <string>

namespace choreoseg::pipeline {

enum class ErrorKind { Input, Usage };

class PipelineError : public std::runtime_error {
  public:
    PipelineError(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
    ErrorKind kind() const { return kind_; }

  private:
    ErrorKind kind_;
};

// "PATH[:LINE]: problem": a file that cannot be read or makes no sense.
class InputError : public PipelineError {
  public:
    explicit InputError(const std::string& what) : PipelineError(ErrorKind::Input, what) {}
};

// "OPTION: problem": choices that cannot go together (both a song and a grid file, ...).
// `option` is the request field's command-line spelling ("--grid").
class UsageError : public PipelineError {
  public:
    UsageError(const std::string& option, const std::string& problem)
        : PipelineError(ErrorKind::Usage, option + ": " + problem), option_(option) {}
    const std::string& option() const { return option_; }

  private:
    std::string option_;
};

// Throws InputError unless `path` names a readable regular file.
void require_readable_file(const std::string& path);

}  // namespace choreoseg::pipeline

// SPDX-License-Identifier: GPL-3.0-or-later
// Conventions every subcommand keeps: exit codes, errors that name the file, atomic output.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "choreoseg/pipeline/pipeline_error.h"

namespace choreoseg::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitInputError = 1,   // input that cannot be processed; the message names the file
    kExitUsageError = 2,   // bad flags or arguments
    kExitCheckFailed = 3,  // a requested check (e.g. --check-bpm) did not agree
};

// An input that cannot be processed. what() is one line: "PATH[:LINE]: problem". The
// pipeline's own, so its errors and the commands' map to the same exit code.
using InputError = pipeline::InputError;

// Throws InputError unless `path` names a readable regular file.
using pipeline::require_readable_file;

// Writes `content` to stdout when path is empty or "-". A new path or a regular file gets a
// temporary file in its directory, flushed to disk, then renamed over it, so a reader never
// sees a half-written result. A symbolic link is followed and its target replaced that way
// (the link stays); a device or FIFO is written in place, never replaced. A directory or
// socket is refused. Throws InputError naming the path when it cannot.
void write_output(const std::string& path, const std::string& content);

// For subcommands whose issue has not landed: says so on stderr, returns kExitInputError.
int not_built_yet(const std::string& command, int issue);

// The subcommand chosen on the command line, run after parsing succeeds.
using CommandRunner = std::function<int()>;

}  // namespace choreoseg::cli

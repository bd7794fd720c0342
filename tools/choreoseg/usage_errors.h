// SPDX-License-Identifier: GPL-3.0-or-later
// How the command line reports what went wrong: one line "choreoseg SUBCOMMAND: problem",
// made printable (quote_input.h), with "did you mean --bpm?" for a misspelt flag and
// "did you mean 'segment'?" for a misspelt subcommand.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace choreoseg::cli {

// "choreoseg segment" for the subcommand chosen on the command line (the first one named in
// argv when parsing stopped early), "choreoseg" when none was.
std::string command_prefix(const CLI::App& app, int argc, const char* const* argv);

// The candidate closest to `word` by edit distance (a swap of two neighbours counts one),
// or empty when none is close enough to be a plausible slip.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// Prints a parse error on stderr as one line (plus nothing else); returns kExitUsageError.
int print_usage_error(const CLI::App& app, const CLI::Error& e, int argc, const char* const* argv);

// Prints an error raised while running as "PREFIX: what", made printable.
void print_run_error(const std::string& prefix, const std::string& what);

}  // namespace choreoseg::cli

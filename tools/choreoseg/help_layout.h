// SPDX-License-Identifier: GPL-3.0-or-later
// `--help` a person can scan: options under a few headings (Input, Grid, Method, Output,
// Run, Advanced) instead of one flat list of thirty, and worked examples at the end.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

namespace choreoseg::cli {

// Puts every option of `cmd` under its heading and adds `examples` (one command line each)
// as the help's footer. Call it after the last option is added.
void arrange_help(CLI::App* cmd, const std::vector<std::string>& examples);

// Lists an option's names as "-q, --quiet" and a switch as "--x, --no-x" (CLI11 alone writes
// "--x,--no-x{false}"). Set it on the app before adding subcommands: they inherit it.
std::shared_ptr<CLI::Formatter> help_formatter();

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
// `--help` a person can scan: options under a few headings (Input, Grid, Method, Output,
// Run, Advanced) instead of one flat list of thirty, and worked examples at the end.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace choreoseg::cli {

// Puts every option of `cmd` under its heading and adds `examples` (one command line each)
// as the help's footer. Call it after the last option is added.
void arrange_help(CLI::App* cmd, const std::vector<std::string>& examples);

}  // namespace choreoseg::cli

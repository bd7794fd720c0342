// SPDX-License-Identifier: GPL-3.0-or-later
// Switches are flags (`--learned-decision`, `--no-learned-decision`), but they took a value
// before ("--learned-decision false"), and scripts and recorded runs still say so: the old
// spelling is joined into the flag's own "--x=false" before parsing, so it keeps its meaning.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace choreoseg::cli {

// argv[1..] with every "--x VALUE" joined into "--x=VALUE" where --x is a switch of some
// subcommand of `app` (a flag with a "--no-x" negation) and VALUE is a truth word
// (true/false, on/off, yes/no, 1/0). Anything else is left as it is.
std::vector<std::string> join_switch_values(const CLI::App& app, int argc, const char* const* argv);

}  // namespace choreoseg::cli

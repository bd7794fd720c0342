// SPDX-License-Identifier: GPL-3.0-or-later
// Each subcommand registers itself on the app; when chosen, it sets `selected`.
#pragma once

#include <CLI/CLI.hpp>

#include "choreoseg/cli_common.h"

namespace choreoseg::cli {

void add_beats_command(CLI::App& app, CommandRunner& selected);
void add_inspect_command(CLI::App& app, CommandRunner& selected);
void add_segment_command(CLI::App& app, CommandRunner& selected);
void add_eval_command(CLI::App& app, CommandRunner& selected);
void add_batch_command(CLI::App& app, CommandRunner& selected);
void add_report_command(CLI::App& app, CommandRunner& selected);
void add_plot_command(CLI::App& app, CommandRunner& selected);
void add_synth_command(CLI::App& app, CommandRunner& selected);
void add_help_parameters_command(CLI::App& app, CommandRunner& selected);

// `eval` has one subcommand per kind of truth; each lives in its own file.
void add_eval_beats_command(CLI::App& eval, CommandRunner& selected);
void add_eval_boundaries_command(CLI::App& eval, CommandRunner& selected);

}  // namespace choreoseg::cli

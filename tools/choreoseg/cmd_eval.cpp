// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval beats|boundaries`: score predictions against truth.
#include "choreoseg/commands.h"

namespace choreoseg::cli {

void add_eval_command(CLI::App& app, CommandRunner& selected) {
    auto* cmd = app.add_subcommand("eval", "Score predicted beats or boundaries against ground truth");
    cmd->require_subcommand(1);
    add_eval_beats_command(*cmd, selected);
    add_eval_boundaries_command(*cmd, selected);
}

}  // namespace choreoseg::cli

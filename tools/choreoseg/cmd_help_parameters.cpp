// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg help-parameters --markdown`: the reference page of every tunable (hidden from
// the command list; it exists to regenerate docs/parameters.md).
#include <iostream>
#include <memory>

#include "choreoseg/commands.h"
#include "parameters_page.h"

namespace choreoseg::cli {

void add_help_parameters_command(CLI::App& app, CommandRunner& selected) {
    auto markdown = std::make_shared<bool>(false);
    auto* cmd = app.add_subcommand("help-parameters", "Print every tunable's reference page");
    cmd->group("");  // hidden: docs/parameters.md is where people read it
    cmd->add_flag("--markdown", *markdown, "As Markdown (the only format)")->required();
    cmd->callback([markdown, &selected] {
        selected = [] {
            std::cout << parameters_markdown();
            return kExitOk;
        };
    });
}

}  // namespace choreoseg::cli

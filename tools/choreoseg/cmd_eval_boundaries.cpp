// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval boundaries --truth FILE --pred FILE`: precision/recall/F1 (issue 5).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct EvalBoundariesOptions {
    std::string truth;
    std::string pred;
};
}  // namespace

void add_eval_boundaries_command(CLI::App& eval, CommandRunner& selected) {
    auto opts = std::make_shared<EvalBoundariesOptions>();
    auto* cmd = eval.add_subcommand("boundaries", "Boundary precision, recall and F1");
    cmd->add_option("--truth", opts->truth, "Reference boundaries")->required();
    cmd->add_option("--pred", opts->pred, "Predicted boundaries")->required();
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->truth);
            require_readable_file(opts->pred);
            return not_built_yet("eval boundaries", 5);
        };
    });
}

}  // namespace choreoseg::cli

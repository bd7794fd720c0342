// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval beats --truth FILE --pred FILE`: MIREX-style beat metrics (issue 3).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct EvalBeatsOptions {
    std::string truth;
    std::string pred;
};
}  // namespace

void add_eval_beats_command(CLI::App& eval, CommandRunner& selected) {
    auto opts = std::make_shared<EvalBeatsOptions>();
    auto* cmd = eval.add_subcommand("beats", "Beat metrics: F-measure, CMLt, AMLt, P-score, Cemgil");
    cmd->add_option("--truth", opts->truth, "Reference beats")->required();
    cmd->add_option("--pred", opts->pred, "Estimated beats")->required();
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->truth);
            require_readable_file(opts->pred);
            return not_built_yet("eval beats", 3);
        };
    });
}

}  // namespace choreoseg::cli

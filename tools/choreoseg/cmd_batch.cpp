// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg batch DIR|MANIFEST --out DIR`: whole databases (issue 6).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct BatchOptions {
    std::string input;
    std::string out_dir;
};
}  // namespace

void add_batch_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<BatchOptions>();
    auto* cmd = app.add_subcommand("batch", "Segment or tempo-check a directory or manifest of items");
    cmd->add_option("input", opts->input, "Directory of mocap+audio pairs, or a manifest CSV")->required();
    cmd->add_option("--out", opts->out_dir, "Output directory");
    cmd->callback([opts, &selected] {
        selected = [opts] { return not_built_yet("batch", 6); };
    });
}

}  // namespace choreoseg::cli

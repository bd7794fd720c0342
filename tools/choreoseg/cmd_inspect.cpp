// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg inspect MOCAP`: what a user needs to trust a mocap file (issue 4).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct InspectOptions {
    std::string mocap;
    std::string output;
};
}  // namespace

void add_inspect_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<InspectOptions>();
    auto* cmd = app.add_subcommand("inspect", "Show a mocap file's skeleton, body map and detector candidates");
    cmd->add_option("mocap", opts->mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->mocap);
            return not_built_yet("inspect", 4);
        };
    });
}

}  // namespace choreoseg::cli

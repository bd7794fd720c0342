// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg plot MOCAP --audio SONG -o FILE.svg` (issue 9).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct PlotOptions {
    std::string mocap;
    std::string audio;
    std::string output;
};
}  // namespace

void add_plot_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<PlotOptions>();
    auto* cmd = app.add_subcommand("plot", "Write a static SVG of the segmentation timeline");
    cmd->add_option("mocap", opts->mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("--audio", opts->audio, "The dance's soundtrack");
    cmd->add_option("-o,--output", opts->output, "Output file");
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->mocap);
            return not_built_yet("plot", 9);
        };
    });
}

}  // namespace choreoseg::cli

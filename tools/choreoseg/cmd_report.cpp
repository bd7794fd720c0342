// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg report MOCAP --audio SONG -o FILE.html` (issue 9).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct ReportOptions {
    std::string mocap;
    std::string audio;
    std::string output;
};
}  // namespace

void add_report_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<ReportOptions>();
    auto* cmd = app.add_subcommand("report", "Write a self-contained HTML page: timeline, dancing figure, boundaries");
    cmd->add_option("mocap", opts->mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("--audio", opts->audio, "The dance's soundtrack");
    cmd->add_option("-o,--output", opts->output, "Output file");
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->mocap);
            return not_built_yet("report", 9);
        };
    });
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment MOCAP --audio SONG`: the choreographic primitives of a dance (issue 5).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct SegmentOptions {
    std::string mocap;
    std::string audio;
    std::string output;
};
}  // namespace

void add_segment_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<SegmentOptions>();
    auto* cmd = app.add_subcommand("segment", "Segment a dance into choreographic primitives");
    cmd->add_option("mocap", opts->mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("--audio", opts->audio, "The dance's soundtrack");
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->mocap);
            if (!opts->audio.empty()) require_readable_file(opts->audio);
            return not_built_yet("segment", 5);
        };
    });
}

}  // namespace choreoseg::cli

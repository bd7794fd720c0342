// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats SONG`: the beat grid heard from the music (issue 3).
#include <memory>

#include "choreoseg/commands.h"

namespace choreoseg::cli {

namespace {
struct BeatsOptions {
    std::string song;
    std::string output;
    std::string format = "json";
};
}  // namespace

void add_beats_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<BeatsOptions>();
    auto* cmd = app.add_subcommand("beats", "Estimate tempo, beats, downbeats and 8-counts of a song");
    cmd->add_option("song", opts->song, "Audio file (WAV, FLAC, OGG, MP3)")->required();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->add_option("--format", opts->format, "Output format")
        ->check(CLI::IsMember({"json", "beats", "labels"}));
    cmd->callback([opts, &selected] {
        selected = [opts] {
            require_readable_file(opts->song);
            return not_built_yet("beats", 3);
        };
    });
}

}  // namespace choreoseg::cli

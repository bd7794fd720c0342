// SPDX-License-Identifier: GPL-3.0-or-later
#include <iostream>

#include "choreoseg/commands.h"

int main(int argc, char** argv) {
    using namespace choreoseg::cli;
    CLI::App app{
        "choreoseg: cut dance motion capture into choreographic primitives using its soundtrack.\n"
        "Method: Okada et al., \"Dance Motion Segmentation Method based on Choreographic Primitives\"."};
    app.set_version_flag("--version", std::string("choreoseg ") + CHOREOSEG_VERSION);
    app.require_subcommand(1);

    CommandRunner selected;
    add_beats_command(app, selected);
    add_inspect_command(app, selected);
    add_segment_command(app, selected);
    add_eval_command(app, selected);
    add_batch_command(app, selected);
    add_report_command(app, selected);
    add_plot_command(app, selected);
    add_synth_command(app, selected);

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitUsageError;
    }
    if (!selected) return kExitUsageError;
    try {
        return selected();
    } catch (const CLI::ParseError& e) {  // a subcommand's own late argument check
        std::cerr << "choreoseg: " << e.what() << "\n";
        return kExitUsageError;
    } catch (const std::exception& e) {
        std::cerr << "choreoseg: " << e.what() << "\n";
        return kExitInputError;
    }
}

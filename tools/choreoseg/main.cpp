// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "choreoseg/commands.h"
#include "choreoseg/core/input_limits.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "help_layout.h"
#include "number_checks.h"
#include "switch_arguments.h"
#include "usage_errors.h"

int main(int argc, char** argv) {
    using namespace choreoseg::cli;
    CLI::App app{
        "choreoseg: cut dance motion capture into choreographic primitives using its soundtrack.\n"
        "Method: Okada et al., \"Dance Motion Segmentation Method based on Choreographic Primitives\"."};
    app.formatter(help_formatter());
    app.set_version_flag("--version", std::string("choreoseg ") + CHOREOSEG_VERSION);
    app.require_subcommand(1);
    // The one input limit a user may need to raise (docs/limits.md); it may follow the
    // subcommand, so subcommands hand options they do not know up to here.
    double max_mocap_mb = static_cast<double>(choreoseg::input_limits().max_mocap_file_bytes >> 20);
    app.add_option("--max-mocap-mb", max_mocap_mb, "Largest mocap text file read, in MiB (default 1024)")
        ->check(positive_number());
    app.fallthrough();

    CommandRunner selected;
    add_beats_command(app, selected);
    add_inspect_command(app, selected);
    add_segment_command(app, selected);
    add_eval_command(app, selected);
    add_batch_command(app, selected);
    add_report_command(app, selected);
    add_plot_command(app, selected);
    add_synth_command(app, selected);
    add_help_parameters_command(app, selected);

    const std::vector<std::string> args = join_switch_values(app, argc, argv);
    std::vector<const char*> joined_argv{argv[0]};
    for (const std::string& a : args) joined_argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(joined_argv.size()), joined_argv.data());
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return print_usage_error(app, e, argc, argv);
    }
    if (!selected) return kExitUsageError;
    choreoseg::input_limits().max_mocap_file_bytes = static_cast<std::uint64_t>(max_mocap_mb * 1048576.0);
    const std::string prefix = command_prefix(app, argc, argv);
    try {
        return selected();
    } catch (const CLI::ParseError& e) {  // a subcommand's own late argument check
        print_run_error(prefix, e.what());
        return kExitUsageError;
    } catch (const choreoseg::pipeline::UsageError& e) {  // a request the pipeline refused
        print_run_error(prefix, e.what());
        return kExitUsageError;
    } catch (const std::exception& e) {
        print_run_error(prefix, e.what());
        return kExitInputError;
    }
}

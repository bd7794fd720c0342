// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg plot MOCAP --audio SONG -o FILE.svg`: the report's timeline as a
// static SVG, for papers and README pictures.
#include <memory>

#include "choreoseg/commands.h"
#include "flag_rules.h"
#include "help_layout.h"
#include "choreoseg/report_inputs.h"
#include "choreoseg/report_svg.h"
#include "number_checks.h"
#include "text_format.h"

namespace choreoseg::cli {

namespace {
struct PlotOptions {
    report::ReportInputs in;
    report::SvgOptions svg;
};

int run(const PlotOptions& o) {
    if (writes_to_terminal(o.in.output))
        throw CLI::ValidationError("-o", "an SVG picture would fill the terminal; give -o timeline.svg (or pipe it: | cat)");
    if (o.svg.to_s && o.svg.from_s && *o.svg.to_s <= *o.svg.from_s)
        throw CLI::ValidationError("--to", "must be later than --from");
    const auto data = report::gather_report_data(o.in);
    write_output(o.in.output, report::render_timeline_svg(data, o.svg));
    return kExitOk;
}
}  // namespace

void add_plot_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<PlotOptions>();
    auto* cmd = app.add_subcommand("plot", "Write a static SVG of the segmentation timeline");
    report::add_report_input_options(cmd, opts->in);
    cmd->add_option("--from", opts->svg.from_s, "Start of the window shown (audio time, s; default 0)");
    cmd->add_option("--to", opts->svg.to_s, "End of the window shown (audio time, s; default the end)");
    cmd->add_option("--width", opts->svg.width_px, "Width of the picture in pixels (default 1200)")
        ->check(number_in(300, 20000));
    arrange_help(cmd, {"choreoseg plot dance.bvh --audio song.wav -o timeline.svg",
                       "choreoseg plot dance.bvh --segments seg.json --from 10 --to 40 --width 1600 -o part.svg"});
    cmd->callback([opts, cmd, &selected] {
        refuse_ignored_flags(*cmd);
        selected = [opts] { return run(*opts); };
    });
}

}  // namespace choreoseg::cli

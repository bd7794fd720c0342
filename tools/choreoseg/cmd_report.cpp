// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg report MOCAP --audio SONG [--truth FILE] -o FILE.html`: one
// self-contained page with the timeline, the dancing figure and the boundaries.
#include <filesystem>
#include <memory>

#include "choreoseg/commands.h"
#include "flag_rules.h"
#include "help_layout.h"
#include "choreoseg/report_audio.h"
#include "choreoseg/report_html.h"
#include "choreoseg/report_inputs.h"
#include "text_format.h"

namespace choreoseg::cli {

namespace {
struct ReportOptions {
    report::ReportInputs in;
    bool embed_audio = false;
};

// The page finds the soundtrack relative to itself, so page and song can move together.
std::string audio_src_for(const std::string& audio, const std::string& output) {
    namespace fs = std::filesystem;
    if (output.empty() || output == "-") return fs::path(audio).generic_string();
    const fs::path page_dir = fs::absolute(fs::path(output)).parent_path();
    return fs::relative(fs::absolute(audio), page_dir).generic_string();
}

int run(const ReportOptions& o) {
    if (writes_to_terminal(o.in.output))
        throw CLI::ValidationError("-o", "an HTML page would fill the terminal; give -o report.html (or pipe it: | cat)");
    auto data = report::gather_report_data(o.in);
    if (!o.in.audio().empty())
        data.audio_src = o.embed_audio ? report::audio_data_uri(o.in.audio()) : audio_src_for(o.in.audio(), o.in.output);
    write_output(o.in.output, report::render_report_html(data));
    return kExitOk;
}
}  // namespace

void add_report_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<ReportOptions>();
    auto* cmd = app.add_subcommand("report", "Write a self-contained HTML page: timeline, dancing figure, boundaries");
    report::add_report_input_options(cmd, opts->in);
    cmd->add_flag("--embed-audio", opts->embed_audio, "Put the soundtrack inside the page (base64) instead of linking it");
    arrange_help(cmd, {"choreoseg report dance.bvh --audio song.wav --truth truth.csv -o report.html",
                       "choreoseg report dance.bvh --segments seg.json --audio song.wav --embed-audio -o page.html"});
    cmd->callback([opts, cmd, &selected] {
        refuse_ignored_flags(*cmd);
        selected = [opts] { return run(*opts); };
    });
}

}  // namespace choreoseg::cli

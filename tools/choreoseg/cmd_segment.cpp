// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment MOCAP --audio SONG`: the choreographic primitives of a dance.
// The pipeline itself is pipeline/run_segmentation.h; this file is the command's outputs.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "choreoseg/commands.h"
#include "choreoseg/motion/bvh_writer.h"
#include "flag_rules.h"
#include "help_layout.h"
#include "segment_clips.h"
#include "choreoseg/motion/mocap_formats.h"
#include "segment_json.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "segment_request_cli.h"
#include "json_rounding.h"
#include "text_format.h"

namespace choreoseg::cli {

namespace {
struct SegmentOptions {
    SegmentFlags request;
    std::string output;
    std::string format;  // empty: text on a terminal, json otherwise
    std::string clips_dir;
    bool candidates = false;
};

int run(const SegmentOptions& o) {
    const pipeline::SegmentResult r = pipeline::run_segmentation(o.request.to_request());
    std::string out;
    const std::string format = o.format.empty() ? default_format(o.output) : o.format;
    if (format == "text")
        out = segments_text(rounded_for_output(segment_result_json(r, o.candidates)));
    else if (format == "csv")
        out = segments_csv(r);
    else if (format == "labels")
        out = segments_labels(r);
    else
        out = json_output_text(segment_result_json(r, o.candidates));
    if (!o.clips_dir.empty()) write_segment_clips(o.clips_dir, r);
    write_output(o.output, out);
    return kExitOk;
}
}  // namespace

void add_segment_command(CLI::App& app, CommandRunner& selected) {
    auto o = std::make_shared<SegmentOptions>();
    auto* cmd = app.add_subcommand("segment", "Segment a dance into choreographic primitives");
    cmd->add_option("mocap", o->request.request.mocap.path, "Mocap file (" + motion::mocap_format_descriptions() + ")")->required();
    cmd->add_option("-o,--output", o->output, "Write the result here instead of stdout");
    cmd->add_option("--format", o->format,
                    "json, text (a table), csv (one segment a row), labels (Audacity regions); "
                    "default text on a terminal, json otherwise")
        ->check(CLI::IsMember({"json", "text", "csv", "labels"}));
    cmd->add_option("--clips", o->clips_dir, "Write each segment as its own take (BVH or Dance-with-Melody JSON, as the input) into this directory, indexed by clips.csv");
    cmd->add_flag("--boundary-candidates", o->candidates,
                  "JSON: also list every candidate okada weighed, with its features (for fitting the model)");
    add_segment_request_options(cmd, o->request);
    arrange_help(cmd, {"choreoseg segment dance.bvh --audio song.wav --offset 0.25 -o segments.json",
                       "choreoseg segment take.bvh --bpm 130 --first-beat 0.42 --format text"});
    cmd->callback([o, cmd, &selected] {
        refuse_ignored_flags(*cmd);
        selected = [o] { return run(*o); };
    });
}

}  // namespace choreoseg::cli

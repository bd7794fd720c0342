// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_inputs.h"

#include <filesystem>
#include <fstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/report_audio.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/report_builder.h"
#include "json_document.h"
#include "segment_json.h"
#include "number_checks.h"

namespace choreoseg::report {

namespace {
using json = nlohmann::json;

}  // namespace

void add_report_input_options(CLI::App* cmd, ReportInputs& in) {
    cmd->add_option("mocap", in.segment.mocap.path, "Mocap file (" + motion::mocap_format_descriptions() + ")")->required();
    cmd->add_option("--segments", in.segments_file,
                    "A JSON `choreoseg segment` wrote for this take (default: segment it now, with the segment flags given here)");
    cmd->add_option("--truth", in.truth, "Ground-truth boundaries on the audio timeline (times, CSV with time_s, or segment JSON)");
    cmd->add_option("--tolerance-beats", in.tolerance_beats, "Truth matching tolerance in beats")
        ->check(cli::non_negative_number())
        ->capture_default_str();
    cmd->add_option("--title", in.title, "Title shown on the page (default: the mocap file name)");
    cmd->add_option("-o,--output", in.output, "Output file (default stdout)");
    cli::add_segment_request_options(cmd, in.segment);
    in.segment.warning_prefix = "choreoseg " + cmd->get_name();
}

namespace {

// The take's file name; a Dance-with-Melody take is always skeletons.json, so its folder
// (the take's name in that database) tells one page from another.
std::string default_title(const std::string& mocap) {
    namespace fs = std::filesystem;
    const fs::path p(mocap);
    if (p.filename() == "skeletons.json") {
        const std::string folder = fs::absolute(p).parent_path().filename().string();
        if (!folder.empty()) return folder;
    }
    return p.filename().string();
}

}  // namespace

ReportData gather_report_data(const ReportInputs& in) {
    cli::require_readable_file(in.mocap());
    if (!in.audio().empty()) cli::require_readable_file(in.audio());
    if (!in.truth.empty()) cli::require_readable_file(in.truth);

    ReportData d;
    d.title = in.title.empty() ? default_title(in.mocap()) : in.title;
    std::optional<cli::SegmentRun> run;
    if (in.segments_file.empty()) {
        run = cli::run_segment_pipeline(in.segment);
        fill_from_segmentation(d, cli::report_to_json(run->report), "segment output");
        fill_from_motion(d, run->mocap.motion, run->body_map);
    } else {
        fill_from_segmentation(d, cli::read_json_document(in.segments_file), in.segments_file);
        // Read the take the way segment did, so the lanes show what it detected.
        const auto mocap = cli::load_take(in.segment.mocap);
        fill_from_motion(d, mocap.motion, cli::resolve_take_body_map(in.segment.mocap, mocap.motion));
    }
    if (!in.audio().empty()) {
        // The segmentation already heard this file: its novelty is reused, not recomputed.
        const bool heard = run && !run->music.novelty.empty();
        fill_from_audio(d, heard ? read_audio_track(in.audio(), run->music.novelty, run->music.novelty_rate_hz)
                                 : read_audio_track(in.audio()));
    }

    if (!in.truth.empty()) {
        const auto truth = cli::read_boundary_file(in.truth);
        if (d.beats.size() < 2) throw cli::InputError(in.truth + ": scoring needs a beat grid of two beats or more");
        fill_truth(d, truth.times_s, in.tolerance_beats);
    }
    return d;
}

}  // namespace choreoseg::report

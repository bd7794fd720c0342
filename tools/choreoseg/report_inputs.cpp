// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_inputs.h"

#include <filesystem>
#include <fstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/report_audio.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/report_builder.h"
#include "choreoseg/pipeline/json_document.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "segment_json.h"
#include "number_checks.h"

namespace choreoseg::report {

namespace {
using json = nlohmann::json;

}  // namespace

void add_report_input_options(CLI::App* cmd, ReportInputs& in) {
    cmd->add_option("mocap", in.segment.request.mocap.path, "Mocap file (" + motion::mocap_format_descriptions() + ")")->required();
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
    if (in.segments_file.empty()) {
        auto request = in.segment.to_request();
        request.hearing.envelope_step_s = kEnvelopeStep_s;
        const auto run = pipeline::run_segmentation(request);
        fill_from_result(d, run);
        fill_from_motion(d, run.take.motion, run.body_map,
                         DetectedMotion{run.features, run.candidates, run.symmetry,
                                        run.detectors.symmetry.theta_dif_threshold_deg});
        // The run heard the song once; its envelope and novelty are drawn, nothing is decoded again.
        if (run.song) fill_from_audio(d, audio_track(*run.song));
    } else {
        fill_from_segmentation(d, pipeline::read_json_document(in.segments_file), in.segments_file);
        // A segment JSON holds no motion: the take is read and searched the way segment does,
        // with the detector settings given here, so the lanes show what it detected.
        const auto& r = in.segment.request;
        const auto take = pipeline::detect_take(r.mocap, r.detectors);
        fill_from_motion(d, take.read.take.motion, take.read.body_map,
                         DetectedMotion{take.read.features, take.candidates, take.symmetry,
                                        take.detectors.symmetry.theta_dif_threshold_deg});
        if (!in.audio().empty()) fill_from_audio(d, hear_audio_track(in.audio()));
    }
    if (!in.truth.empty()) {
        const auto truth = cli::read_boundary_file(in.truth);
        if (d.beats.size() < 2) throw cli::InputError(in.truth + ": scoring needs a beat grid of two beats or more");
        fill_truth(d, truth.times_s, in.tolerance_beats);
    }
    return d;
}

}  // namespace choreoseg::report

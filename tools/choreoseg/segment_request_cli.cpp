// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_request_cli.h"

#include <iostream>
#include <vector>

#include "choreoseg/fusion/method.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/trackers.h"
#include "number_checks.h"
#include "detector_params_cli.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"

namespace choreoseg::cli {

std::vector<std::string> method_choices() {
    std::vector<std::string> out;
    for (auto m : fusion::all_methods()) out.emplace_back(fusion::method_name(m));
    return out;
}

pipeline::SegmentRequest SegmentFlags::to_request() const {
    pipeline::SegmentRequest r = request;
    const auto m = fusion::parse_method(method);
    if (!m) throw pipeline::UsageError("--method", "unknown method " + method);
    r.method = *m;
    const auto t = pipeline::parse_tracker(tracker);
    if (!t) throw pipeline::UsageError("--tracker", "unknown tracker " + tracker);
    r.tracker = *t;
    if (grid_from == "audio")
        r.grid_from = pipeline::GridChoice::Heard;
    else if (grid_from == "motion")
        r.grid_from = pipeline::GridChoice::Motion;
    else if (!grid_from.empty())
        throw pipeline::UsageError("--grid-from", "audio or motion");
    if (offset_set) r.offset_s = offset_s;
    r.on_warning = [prefix = warning_prefix](const std::string& w) { std::cerr << prefix << ": " << w << "\n"; };
    return r;
}

void add_segment_request_options(CLI::App* cmd, SegmentFlags& f) {
    auto& r = f.request;
    cmd->add_option("--audio", r.audio, "The dance's soundtrack (WAV, FLAC, OGG, MP3)");
    cmd->add_option("--grid", r.grid_file, "A beats JSON from `choreoseg beats` instead of hearing --audio");
    cmd->add_option("--method", f.method, "Segmentation method")->check(CLI::IsMember(method_choices()))->capture_default_str();
    cmd->add_option("--offset", f.offset_s,
                    "Audio time (s) of mocap frame 0 (default 0, or start_position/25 from a Dance-with-Melody "
                    "config.json beside the take)")
        ->each([&f](const std::string&) { f.offset_set = true; })
        ->capture_default_str();
    cmd->add_option("--grid-from", f.grid_from,
                    "Segment on the heard grid (audio: --audio or --grid) or the dancer's (motion); default: "
                    "the heard or hand-built grid when given, else the motion's")
        ->check(CLI::IsMember({"audio", "motion"}));
    cmd->add_flag("--auto-offset", r.auto_offset, "Estimate the offset by aligning motion beats with the beats");
    cmd->add_option("--offset-range", r.offset_range_s, "With --auto-offset: search within +-this many seconds")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_flag("--count-with-dancer,!--no-count-with-dancer", r.count_with_dancer,
                  "With --audio: hear the song at the dancer's tempo level where it keeps half or double the "
                  "heard one, and count the 8-counts from the dancer's count one where it follows the music "
                  "(default: on)");
    cmd->add_option("--bpm", r.bpm, "Tempo: without --audio builds the grid by hand; with it, holds the tracker there")
        ->check(positive_number());
    cmd->add_option("--first-beat", r.first_beat_s,
                    "Hand-built grid: audio time (s) of a beat that starts an 8-count; the grid extends both ways")
        ->capture_default_str();
    cmd->add_option("--first-downbeat", r.first_downbeat_s,
                    "Audio time (s) of a count 1 that starts an 8-count: pins the heard 8-counts "
                    "to it (the heard beats stay), or places the hand-built grid's (default: the first beat)")
        ->check(non_negative_number());
    cmd->add_option("--meter", r.meter, "Beats per bar (hand-built grid default 4; with --audio, heard)")
        ->check(number_in(1, 16));
    cmd->add_option("--tracker", f.tracker, "Beat tracker for --audio")
        ->check(CLI::IsMember(pipeline::tracker_choices(true)))
        ->capture_default_str();
    cmd->add_option("--mocap-format", r.mocap.format, "Mocap format: " + motion::mocap_format_help())
        ->check(CLI::IsMember(motion::mocap_format_choices()))
        ->capture_default_str();
    cmd->add_option("--fps", r.mocap.fps, "Override the mocap frame rate")->check(positive_number());
    cmd->add_option("--joint", r.mocap.joints, "Name a body role's joint: ROLE=NAME (e.g. left_elbow=LArm2); repeatable");
    cmd->add_option("--profile,--body-profile", r.mocap.body_profile,
                    "Body map profile: JSON {\"left_elbow\": \"NAME\", ...} or the built-in dance-with-melody-23");
    add_tracker_param_options(cmd, r.hearing);
    add_segment_param_options(cmd, r.params);
    add_detector_param_options(cmd, r.detectors);
    cmd->add_option("--boundary-model", r.boundary_model_file,
                    "okada: boundary model JSON from tools/train/fit_boundary_model.py (default: the shipped one)");
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "choreoseg/commands.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/report_audio.h"
#include "choreoseg/report_builder.h"
#include "segment_json.h"

namespace choreoseg::report {

namespace {
using nlohmann::json;

// Segment options that take a value, and the ones that are flags: passed through unchanged,
// so `report` segments exactly as `segment` with the same flags would.
const std::vector<std::pair<const char*, const char*>> kSegmentValueOptions = {
    {"--method", "Segmentation method (see `segment --help`)"},
    {"--grid", "A beats JSON instead of hearing --audio"},
    {"--offset", "Audio time (s) of mocap frame 0"},
    {"--offset-range", "With --auto-offset: search within +-this many seconds"},
    {"--bpm", "Tempo: builds the grid by hand without --audio"},
    {"--first-beat", "Hand-built grid: a beat that starts an 8-count (s)"},
    {"--first-downbeat", "Hand-built grid: the first 8-count start (s)"},
    {"--meter", "Hand-built grid: beats per bar"},
    {"--tracker", "Beat tracker for --audio"},
    {"--snap-window-beats", "See `segment --help`"},
    {"--footstep-interval-tolerance-beats", "See `segment --help`"},
    {"--footstep-min-equal-intervals", "See `segment --help`"},
    {"--min-segment-beats", "See `segment --help`"},
    {"--merge-window-beats", "See `segment --help`"},
};
const std::vector<std::pair<const char*, const char*>> kSegmentFlags = {
    {"--auto-offset", "Estimate the offset by aligning motion beats with the beats"},
};

std::string fmt_number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

json read_json_file(const std::string& path) {
    cli::require_readable_file(path);
    std::ifstream in(path, std::ios::binary);
    try {
        return json::parse(in);
    } catch (const json::exception& e) {
        throw cli::InputError(path + ": not JSON (" + std::string(e.what()).substr(0, 80) + ")");
    }
}

// Runs the `segment` subcommand in this process, writing its JSON to a temporary file.
json run_segment(const std::vector<std::string>& args) {
    namespace fs = std::filesystem;
    const fs::path tmp = fs::temp_directory_path() / ("choreoseg-report-" + std::to_string(::getpid()) + ".json");
    CLI::App app{"choreoseg"};
    cli::CommandRunner runner;
    cli::add_segment_command(app, runner);
    std::vector<std::string> argv = {"choreoseg", "segment"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"-o", tmp.string()});
    std::vector<char*> ptrs;
    for (auto& a : argv) ptrs.push_back(a.data());
    app.parse(static_cast<int>(ptrs.size()), ptrs.data());
    if (!runner) throw cli::InputError("segment: nothing to run");
    const int rc = runner();
    if (rc != cli::kExitOk) throw cli::InputError("segment failed (exit " + std::to_string(rc) + ")");
    json j = read_json_file(tmp.string());
    std::error_code ec;
    fs::remove(tmp, ec);
    return j;
}
}  // namespace

void add_report_input_options(CLI::App* cmd, ReportInputs& in) {
    cmd->add_option("mocap", in.mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("--audio", in.audio, "The dance's soundtrack");
    cmd->add_option("--segments", in.segments_file,
                    "A JSON `choreoseg segment` wrote for this take (default: segment it now, with the segment flags given here)");
    cmd->add_option("--truth", in.truth, "Ground-truth boundaries on the audio timeline (times, CSV with time_s, or segment JSON)");
    cmd->add_option("--tolerance-beats", in.tolerance_beats, "Truth matching tolerance in beats (default 0.5)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--title", in.title, "Title shown on the page (default: the mocap file name)");
    cmd->add_option("-o,--output", in.output, "Output file (default stdout)");
    cmd->add_option("--mocap-format", in.mocap_format, "auto (default), bvh, dwm-json")
        ->check(CLI::IsMember({"auto", "bvh", "dwm-json"}));
    cmd->add_option("--fps", in.fps, "Override the mocap frame rate")->check(CLI::PositiveNumber);
    cmd->add_option("--joint", in.joints, "Name a body role's joint: ROLE=NAME; repeatable");
    cmd->add_option("--body-profile", in.body_profile, "Body map profile (JSON file or a built-in name)");
    for (const auto& [name, help] : kSegmentValueOptions) cmd->add_option(name, in.segment_values[name], help);
    for (const auto& [name, help] : kSegmentFlags) cmd->add_flag(name, in.segment_flags[name], help);
}

std::vector<std::string> segment_arguments(const ReportInputs& in) {
    std::vector<std::string> a = {in.mocap};
    if (!in.audio.empty()) a.insert(a.end(), {"--audio", in.audio});
    a.insert(a.end(), {"--mocap-format", in.mocap_format});
    if (in.fps) a.insert(a.end(), {"--fps", fmt_number(*in.fps)});
    for (const auto& j : in.joints) a.insert(a.end(), {"--joint", j});
    if (!in.body_profile.empty()) a.insert(a.end(), {"--body-profile", in.body_profile});
    for (const auto& [name, value] : in.segment_values)
        if (!value.empty()) a.insert(a.end(), {name, value});
    for (const auto& [name, on] : in.segment_flags)
        if (on) a.push_back(name);
    return a;
}

ReportData gather_report_data(const ReportInputs& in) {
    cli::require_readable_file(in.mocap);
    if (!in.audio.empty()) cli::require_readable_file(in.audio);
    if (!in.truth.empty()) cli::require_readable_file(in.truth);

    ReportData d;
    d.title = in.title.empty() ? std::filesystem::path(in.mocap).filename().string() : in.title;
    const json seg = in.segments_file.empty() ? run_segment(segment_arguments(in)) : read_json_file(in.segments_file);
    fill_from_segmentation(d, seg, in.segments_file.empty() ? std::string("segment output") : in.segments_file);

    // The same loading and body map segment used, so the lanes show what it detected.
    const auto format = motion::parse_mocap_format(in.mocap_format);
    const auto mocap = motion::load_mocap(in.mocap, format.value_or(motion::MocapFormat::Auto), in.fps);
    motion::BodyMapOverrides overrides;
    if (!in.body_profile.empty()) overrides = motion::read_body_profile(in.body_profile);
    overrides.source = "--joint";
    for (const auto& spec : in.joints) motion::add_joint_override(overrides, spec);
    motion::BodyMap map;
    try {
        map = motion::resolve_body_map(mocap.motion, overrides);
    } catch (const motion::BodyMapError& e) {
        throw cli::InputError(in.mocap + ": " + e.what());
    }
    fill_from_motion(d, mocap.motion, map);
    if (!in.audio.empty()) fill_from_audio(d, read_audio_track(in.audio));

    if (!in.truth.empty()) {
        const auto truth = cli::read_boundary_file(in.truth);
        if (d.beats.size() < 2) throw cli::InputError(in.truth + ": scoring needs a beat grid of two beats or more");
        fill_truth(d, truth.times_s, in.tolerance_beats);
    }
    return d;
}

}  // namespace choreoseg::report

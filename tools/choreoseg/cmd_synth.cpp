// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg synth --library LIB (--audio SONG | --bpm N --beats K) -o OUT.bvh`: a new dance
// for a new song, composed from segmented primitives (Okada et al. section 5.2). The
// composing is pipeline/synthesize.h; this file reads the library and writes the result.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "choreoseg/commands.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/pipeline/synthesize.h"
#include "segment_json.h"
#include "synth_library.h"
#include "synth_plan_json.h"
#include "number_checks.h"
#include "json_rounding.h"

namespace choreoseg::cli {

namespace {
struct SynthOptions {
    std::string library;
    std::string audio;
    double bpm = 0.0;
    std::size_t beats = 0;
    double first_beat_s = 0.0;
    int meter = 4;
    std::string order = "match";
    std::uint64_t seed = 1;
    double offset_s = 0.0;
    std::string output;
    std::string plan;
    fusion::LibraryParams library_params;
    fusion::PlannerParams planner;
    fusion::RenderParams render;
};

// What the plan says of the target: the song and its length, or the silent grid's settings;
// and its grid.
nlohmann::json target_json(const SynthOptions& o, const pipeline::SynthResult& r) {
    nlohmann::json j;
    if (!o.audio.empty())
        j = {{"audio", o.audio}, {"duration_s", r.target.audio->duration_s}};
    else
        j = {{"audio", nullptr}, {"bpm", o.bpm}, {"beats", o.beats}, {"first_beat_s", o.first_beat_s}};
    j["grid"] = manual_grid_json(r.target.grid);
    if (!o.audio.empty()) j["grid"]["tracker"] = r.target.tracker;
    return j;
}

pipeline::SynthRequest request_of(const SynthOptions& o) {
    pipeline::SynthRequest r;
    r.library = o.library;
    r.audio = o.audio;
    r.bpm = o.bpm;
    r.beats = o.beats;
    r.first_beat_s = o.first_beat_s;
    r.meter = o.meter;
    r.offset_s = o.offset_s;
    r.order = o.order == "random" ? pipeline::SynthOrder::Random : pipeline::SynthOrder::Match;
    r.seed = o.seed;
    r.library_params = o.library_params;
    r.planner = o.planner;
    r.render = o.render;
    r.on_warning = [](const std::string& w) { std::cerr << "choreoseg synth: " << w << "\n"; };
    return r;
}

nlohmann::json params_json(const SynthOptions& o) {
    return {{"join_blend_beats", o.render.join_blend_beats},
            {"velocity_weight_beats", o.planner.velocity_weight_beats},
            {"repeat_penalty_h", o.planner.repeat_penalty_h},
            {"repeat_window_beats", o.planner.repeat_window_beats},
            {"off_beat_cost_h_per_beat", o.planner.off_beat_cost_h_per_beat},
            {"continuation_penalty_h", o.planner.continuation_penalty_h},
            {"max_take_share", o.planner.max_take_share},
            {"min_joint_speed_h_per_s", o.library_params.min_joint_speed_h_per_s},
            {"whole_beat_tolerance_beats", o.library_params.whole_beat_tolerance_beats},
            {"offset_s", o.offset_s}};
}

int run(const SynthOptions& o) {
    const pipeline::SynthRequest request = request_of(o);
    pipeline::check_synth_target(request);  // before the library is read
    const pipeline::SynthResult r = pipeline::synthesize(request, read_library(o.library));
    const auto& library = r.library;
    const auto& slots = r.slots;
    const auto& plan = r.plan;
    const auto& dance = r.dance;
    const auto& quality = r.quality;

    std::ostringstream bvh;
    motion::write_bvh(dance.bvh, bvh);
    if (!o.plan.empty()) {
        SynthReport report;
        report.library = o.library;
        report.target = target_json(o, r);
        report.order = o.order;
        report.seed = o.seed;
        report.parameters = params_json(o);
        report.lib = &library;
        report.slots = &slots;
        report.plan = &plan;
        report.dance = &dance;
        report.quality = &quality;
        report.grid = &r.target.grid;
        write_output(o.plan, json_output_text(synth_report_to_json(report)));
    }
    write_output(o.output, bvh.str());
    // With the dance on stdout (-o -), the figures go to stderr so the BVH stays clean.
    (o.output == "-" ? std::cerr : std::cout) << quality_summary(quality, plan, slots.size());
    return kExitOk;
}
}  // namespace

void add_synth_command(CLI::App& app, CommandRunner& selected) {
    auto o = std::make_shared<SynthOptions>();
    auto* cmd = app.add_subcommand("synth", "Compose a new dance for a new song from segmented primitives");
    cmd->add_option("--library", o->library,
                    "Folder of `segment` JSON outputs beside their BVH files, or a manifest listing them")
        ->required();
    cmd->add_option("--audio", o->audio, "The new song (WAV, FLAC, OGG, MP3)");
    cmd->add_option("--bpm", o->bpm, "A silent target: tempo of a hand-built grid")->check(positive_number());
    cmd->add_option("--beats", o->beats, "A silent target: how many beats to dance")->check(number_in(1, 4096));
    cmd->add_option("--first-beat", o->first_beat_s, "A silent target: time (s) of its first beat (default 0)")
        ->check(non_negative_number());
    cmd->add_option("--meter", o->meter, "A silent target: beats per bar (default 4)")->check(number_in(1, 16));
    cmd->add_option("--order", o->order, "match (default: least join cost) or random (the paper's)")
        ->check(CLI::IsMember({"match", "random"}));
    cmd->add_option("--seed", o->seed, "Seed of --order random (default 1)");
    cmd->add_option("--offset", o->offset_s, "Audio time (s) of the output's frame 0 (default 0)")
        ->check(non_negative_number());
    cmd->add_option("-o,--output", o->output, "The new dance (BVH)")->required();
    cmd->add_option("--plan", o->plan, "Write the plan (pieces, joins, quality) as JSON here");
    cmd->add_option("--join-blend-beats", o->render.join_blend_beats,
                    "Slerp blend centred on each join, beats (default 0.5; 0 = cut)")
        ->check(number_in(0.0, 2.0));
    cmd->add_option("--velocity-weight-beats", o->planner.velocity_weight_beats,
                    "Join cost: weight of the velocity mismatch, beats (default 0.25)")
        ->check(non_negative_number());
    cmd->add_option("--repeat-penalty-h", o->planner.repeat_penalty_h,
                    "Join cost of reusing a primitive too soon, body heights (default 0.15)")
        ->check(non_negative_number());
    cmd->add_option("--repeat-window-beats", o->planner.repeat_window_beats,
                    "A reuse within this many beats is too soon (default 32)")
        ->check(non_negative_number());
    cmd->add_option("--off-beat-cost-h-per-beat", o->planner.off_beat_cost_h_per_beat,
                    "match: cost per beat of a primitive whose motion stops off its beats, body heights (default 0.02)")
        ->check(non_negative_number());
    cmd->add_option("--continuation-penalty-h", o->planner.continuation_penalty_h,
                    "match: cost of a join that replays a take's own order, body heights (default 0.05; 0 = "
                    "free, 1 = new transitions only)")
        ->check(non_negative_number());
    cmd->add_option("--max-take-share", o->planner.max_take_share,
                    "match: largest share (0-1) of the dance's beats one take may supply when the library has "
                    "several (default 0.5; 1 = no cap)")
        ->check(number_in(0.0, 1.0));
    cmd->add_option("--min-joint-speed-h-per-s", o->library_params.min_joint_speed_h_per_s,
                    "Segments moving slower than this (joints' mean speed, body heights/s) are standing, not "
                    "primitives (default 0.05)")
        ->check(non_negative_number());
    cmd->callback([o, &selected] { selected = [o] { return run(*o); }; });
}

}  // namespace choreoseg::cli

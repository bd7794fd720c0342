// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg synth --library LIB (--audio SONG | --bpm N --beats K) -o OUT.bvh`: a new dance
// for a new song, composed from segmented primitives (Okada et al. section 5.2).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "choreoseg/commands.h"
#include "choreoseg/fusion/primitive_library.h"
#include "choreoseg/fusion/synth_planner.h"
#include "choreoseg/fusion/synth_quality.h"
#include "choreoseg/fusion/synth_render.h"
#include "choreoseg/fusion/synth_slots.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/motion/motion_quality.h"
#include "choreoseg/pipeline/grid_for.h"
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

struct Target {
    audio::BeatGrid grid;
    std::string name;  // the song, or "--bpm N --beats K"
    nlohmann::json json;
};

Target hear(const SynthOptions& o) {
    Target t;
    if (!o.audio.empty()) {
        auto heard = pipeline::grid_for(pipeline::GridFromAudio{o.audio, {}});
        if (heard.grid.beats.size() < 2)  // the error says it all; the analysis's own warning would repeat it
            throw InputError(o.audio + ": no beats found in the music; nothing to fit a dance to (give --bpm N --beats K)");
        for (const auto& w : heard.warnings) std::cerr << "choreoseg synth: " << w << "\n";
        t.grid = std::move(heard.grid);
        t.name = o.audio;
        t.json = {{"audio", o.audio}, {"duration_s", heard.audio->duration_s}};
    } else {
        pipeline::GridByHand spec;
        spec.bpm = o.bpm;
        spec.meter = o.meter;
        spec.first_beat_s = o.first_beat_s;
        spec.from_s = o.first_beat_s;
        spec.to_s = o.first_beat_s + (static_cast<double>(o.beats) + 0.5) * (60.0 / o.bpm);
        t.grid = pipeline::grid_for(spec).grid;
        char bpm[32];
        std::snprintf(bpm, sizeof bpm, "%g", o.bpm);
        t.name = std::string("--bpm ") + bpm + " --beats " + std::to_string(o.beats);
        t.json = {{"audio", nullptr}, {"bpm", o.bpm}, {"beats", o.beats}, {"first_beat_s", o.first_beat_s}};
    }
    t.json["grid"] = manual_grid_json(t.grid);
    if (!o.audio.empty()) t.json["grid"]["tracker"] = "choreoseg";
    return t;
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
    if (o.audio.empty() == !(o.bpm > 0.0))
        throw CLI::ValidationError("synth", "give the new song (--audio SONG) or a silent grid (--bpm N --beats K), one of them");
    if (o.bpm > 0.0 && o.beats == 0) throw CLI::ValidationError("--beats", "--bpm needs --beats K (K >= 1)");

    auto library = fusion::build_library(read_library(o.library), o.library, o.library_params);
    const Target target = hear(o);
    const auto slots = fusion::slots_from_grid(target.grid, o.offset_s);
    if (slots.empty()) throw InputError(target.name + ": no beats after --offset " + std::to_string(o.offset_s) + " s");
    std::vector<double> periods;
    for (std::size_t b = 1; b < target.grid.beats.size(); ++b) periods.push_back(target.grid.beats[b] - target.grid.beats[b - 1]);
    fusion::rate_beat_alignment(library, motion::median(periods));
    fusion::SynthPlan plan;
    try {
        plan = o.order == "random" ? fusion::plan_random(library.primitives, slots, o.seed, o.planner)
                                   : fusion::plan_match(library.primitives, slots, o.planner);
    } catch (const fusion::PlanError& e) {
        throw InputError(o.library + ": primitives too long for " + target.name + ": " + e.what());
    }
    for (std::size_t h : plan.held_slots)
        std::cerr << "choreoseg synth: " << target.name << ": no combination of primitive lengths fills the "
                  << slots[h].beats << "-beat slot at " << slots[h].start_s << " s; the dancer holds still there\n";
    fusion::RenderParams render = o.render;
    render.hold_until_s = slots.back().end_s;  // a held slot at the end is danced too (standing)
    const auto dance = fusion::render_plan(library, plan, target.grid, o.offset_s, render);
    const auto quality = fusion::measure_synth(library, plan, dance, target.grid);

    std::ostringstream bvh;
    motion::write_bvh(dance.bvh, bvh);
    if (!o.plan.empty()) {
        SynthReport r;
        r.library = o.library;
        r.target = target.json;
        r.order = o.order;
        r.seed = o.seed;
        r.parameters = params_json(o);
        r.lib = &library;
        r.slots = &slots;
        r.plan = &plan;
        r.dance = &dance;
        r.quality = &quality;
        r.grid = &target.grid;
        write_output(o.plan, json_output_text(synth_report_to_json(r)));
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

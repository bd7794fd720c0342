// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats SONG`: the beat grid heard from the music (issue 3); `beats --mocap TAKE`:
// the beat grid seen in the dancer (motion/motion_beat_grid.h).
#include <iostream>
#include <memory>
#include <optional>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/audio/bpm_check.h"
#include "choreoseg/commands.h"
#include "choreoseg/grid_json.h"
#include "number_checks.h"
#include "json_rounding.h"
#include "text_format.h"
#include "choreoseg/motion/motion_beat_grid.h"
#include "motion_grid_json.h"
#include "segment_pipeline.h"

namespace choreoseg::cli {

namespace {
struct BeatsOptions {
    std::string song;
    std::string output;
    std::string format;  // empty: text on a terminal, json otherwise
    std::string tracker = "choreoseg";
    std::string beat_model;  // --tracker net: weights file instead of the shipped ones
    double min_bpm = 60, max_bpm = 200;
    std::optional<double> bpm, check_bpm, first_downbeat;
    std::optional<int> meter;
    double bpm_tolerance_pct = 2.0;  // a manual BPM within 2% of the heard one agrees
    MocapSource mocap;               // --mocap: the grid from the dancer instead of the song
    motion::MotionGridParams motion;  // --tempo-prior, --tempo-prior-width
};

// The grid seen in the dancer; --check-bpm and --first-downbeat apply as to a song.
int run_motion_beats(const BeatsOptions& o) {
    if (!o.song.empty()) throw CLI::ValidationError("--mocap", "give a song or --mocap, not both");
    if (o.bpm) throw CLI::ValidationError("--bpm", "not available with --mocap (use --min-bpm/--max-bpm)");
    if (o.tracker != "choreoseg") throw CLI::ValidationError("--tracker", "not available with --mocap");
    if (o.min_bpm >= o.max_bpm) throw CLI::ValidationError("--min-bpm", "must be below --max-bpm");
    require_readable_file(o.mocap.path);
    const auto take = load_take(o.mocap);
    const auto map = resolve_take_body_map(o.mocap, take.motion);
    const auto features = motion::compute_features(take.motion, map);
    motion::MotionGridParams mp = o.motion;
    mp.min_bpm = o.min_bpm;
    mp.max_bpm = o.max_bpm;
    mp.meter = o.meter;
    auto mg = motion::motion_beat_grid(take.motion, map, features, mp);
    if (!mg.grid.tempo)
        std::cerr << "choreoseg beats: " << o.mocap.path << ": no beat in the motion (" << mg.no_beat_reason << ")\n";
    if (o.first_downbeat && !mg.grid.empty()) audio::pin_eight_count(mg.grid, *o.first_downbeat);
    std::optional<audio::BpmCheck> check;
    if (o.check_bpm)
        check = audio::check_bpm(*o.check_bpm, mg.grid.tempo ? mg.grid.tempo->bpm : 0.0, o.bpm_tolerance_pct);
    std::string text;
    if (o.format == "beats") {
        text = grid_to_beats_text(mg.grid);
    } else if (o.format == "labels") {
        text = grid_to_labels_text(mg.grid);
    } else {
        auto j = motion_grid_to_json(mg, describe_take(o.mocap.path, take));
        if (check) j["check_bpm"] = bpm_check_to_json(*check);
        text = j.dump(2) + "\n";
    }
    write_output(o.output, text);
    if (check && !check->agrees) {
        std::cerr << "choreoseg beats: " << o.mocap.path << ": manual BPM " << check->manual_bpm
                  << " does not agree with the motion's (" << audio::to_string(check->relation) << ")\n";
        return kExitCheckFailed;
    }
    return kExitOk;
}

int run_beats(const BeatsOptions& o) {
    if (!o.mocap.path.empty()) return run_motion_beats(o);
    if (o.song.empty()) throw CLI::ValidationError("song", "give a song (or --mocap TAKE)");
    require_readable_file(o.song);
    audio::AnalysisOptions ao;
    ao.min_bpm = o.min_bpm;
    ao.max_bpm = o.max_bpm;
    ao.bpm = o.bpm;
    ao.meter = o.meter;
    ao.first_downbeat_s = o.first_downbeat;
    ao.tracker = o.tracker == "aubio" ? audio::Tracker::Aubio
                 : o.tracker == "net" ? audio::Tracker::Net
                                      : audio::Tracker::Choreoseg;
    ao.beat_model = o.beat_model;
    if (!o.beat_model.empty() && o.tracker != "net")
        throw CLI::ValidationError("--beat-model", "needs --tracker net");
    if (o.min_bpm >= o.max_bpm) throw CLI::ValidationError("--min-bpm", "must be below --max-bpm");
    audio::AudioAnalysis a;
    try {
        a = audio::analyze_file(o.song, ao);
    } catch (const audio::DecodeError& e) {
        throw InputError(e.what());
    }
    for (const auto& w : a.warnings) std::cerr << "choreoseg beats: " << w << "\n";

    std::optional<audio::BpmCheck> check;
    if (o.check_bpm) {
        // The check compares with the tempo heard freely, not one held near --bpm.
        double est = a.grid.tempo ? a.grid.tempo->bpm : 0.0;
        if (o.bpm) {
            auto free = ao;
            free.bpm.reset();
            const auto heard = audio::analyze_file(o.song, free);
            est = heard.grid.tempo ? heard.grid.tempo->bpm : 0.0;
        }
        check = audio::check_bpm(*o.check_bpm, est, o.bpm_tolerance_pct);
    }
    std::string text;
    const std::string format = o.format.empty() ? default_format(o.output) : o.format;
    if (format == "text") {
        text = grid_text(rounded_for_output(grid_to_json(a, o.tracker.c_str())));
    } else if (format == "beats") {
        text = grid_to_beats_text(a.grid);
    } else if (format == "labels") {
        text = grid_to_labels_text(a.grid);
    } else {
        auto j = grid_to_json(a, o.tracker.c_str());
        if (check) j["check_bpm"] = bpm_check_to_json(*check);
        text = json_output_text(j);
    }
    write_output(o.output, text);
    if (check && !check->agrees) {
        std::cerr << "choreoseg beats: " << o.song << ": manual BPM " << check->manual_bpm
                  << " does not agree with "
                  << (check->estimated_bpm > 0 ? std::to_string(check->estimated_bpm)
                                               : std::string("no tempo"))
                  << " heard (" << audio::to_string(check->relation) << ")\n";
        return kExitCheckFailed;
    }
    return kExitOk;
}
}  // namespace

void add_beats_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<BeatsOptions>();
    auto* cmd =
        app.add_subcommand("beats", "Estimate tempo, beats, downbeats and 8-counts of a song");
    cmd->add_option("song", opts->song, "Audio file (WAV, FLAC, OGG, MP3)");
    cmd->add_option("--mocap", opts->mocap.path,
                    "The grid from a dancer instead of a song: mocap file (BVH, Dance-with-Melody JSON)");
    cmd->add_option("--fps", opts->mocap.fps, "With --mocap: override the take's frame rate")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--tempo-prior", opts->motion.prior_center_bpm,
                    "With --mocap: centre (BPM) of the tempo-level prior")
        ->check(CLI::Range(10.0, 1000.0))
        ->capture_default_str();
    cmd->add_option("--tempo-prior-width", opts->motion.prior_width_octaves,
                    "With --mocap: width (octaves) of the tempo-level prior")
        ->check(CLI::Range(0.05, 10.0))
        ->capture_default_str();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->add_option(
           "--format", opts->format,
           "Output format: json, text (a summary), beats (time<TAB>bar position), labels (Audacity); "
           "default text on a terminal, json otherwise")
        ->check(CLI::IsMember({"json", "text", "beats", "labels"}));
    cmd->add_option("--tracker", opts->tracker,
                    "Beat tracker: choreoseg (default), net (learned activation) or aubio "
                    "(reference)")
        ->check(CLI::IsMember({"choreoseg", "net", "aubio"}));
    cmd->add_option("--beat-model", opts->beat_model,
                    "--tracker net: weights file to use instead of the shipped model");
    cmd->add_option("--min-bpm", opts->min_bpm, "Slowest tempo considered (default 60)")
        ->check(number_in(10.0, 1000.0));
    cmd->add_option("--max-bpm", opts->max_bpm, "Fastest tempo considered (default 200)")
        ->check(number_in(10.0, 1000.0));
    cmd->add_option("--bpm", opts->bpm, "Track beats with the tempo held near this BPM")
        ->check(number_in(10.0, 1000.0));
    cmd->add_option("--check-bpm", opts->check_bpm,
                    "Compare this manual BPM with the heard one; exit 3 if they disagree")
        ->check(number_in(1.0, 10000.0));
    cmd->add_option("--bpm-tolerance", opts->bpm_tolerance_pct,
                    "Tolerance of --check-bpm in percent (default 2)")
        ->check(number_in(0.0, 50.0));
    cmd->add_option("--meter", opts->meter,
                    "Beats per bar (default: decided from the music, 3 or 4)")
        ->check(number_in(1, 16));
    cmd->add_option("--first-downbeat", opts->first_downbeat,
                    "Time (s) of a downbeat that starts an 8-count")
        ->check(non_negative_number());
    cmd->callback([opts, &selected] { selected = [opts] { return run_beats(*opts); }; });
}

}  // namespace choreoseg::cli

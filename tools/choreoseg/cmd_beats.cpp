// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats SONG`: the beat grid heard from the music; `beats --mocap TAKE`:
// the beat grid seen in the dancer (motion/motion_beat_grid.h).
#include <cmath>
#include <cstdio>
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
#include "tracker_params_cli.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/motion/motion_beat_grid.h"
#include "motion_grid_json.h"
#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "choreoseg/pipeline/trackers.h"

namespace choreoseg::cli {

namespace {
struct BeatsOptions {
    std::string song;
    std::string output;
    std::string format;  // empty: text on a terminal, json otherwise
    std::string tracker = "choreoseg";
    std::string beat_model;  // beat-network weights file instead of the shipped ones
    std::string tempo_model;  // tempo-level weights file instead of the shipped ones
    std::string bar_phase;    // "rule" or "learned"; empty: the default (audio::kDefaultBarPhase)
    std::string bar_model;    // bar-phase weights file instead of the shipped ones
    // The tracker's tempo range and tunables (tracker_params_cli.h). The range's defaults are
    // the song's; --mocap takes the dancer's (motion::MotionGridParams) unless they are given.
    audio::AnalysisOptions hearing;
    bool min_bpm_given = false, max_bpm_given = false;
    std::optional<double> bpm, check_bpm, first_downbeat;
    std::optional<int> meter;
    double bpm_tolerance_pct = 2.0;  // a manual BPM within 2% of the heard one agrees
    pipeline::MocapSource mocap;     // --mocap: the grid from the dancer instead of the song
    motion::MotionGridParams motion;  // --tempo-prior, --tempo-prior-width
};

// The settings that shaped this grid, so a result can be reproduced (and the accuracy
// script's cross-validation can tell its cached runs apart).
nlohmann::json parameters_json(const BeatsOptions& o) {
    nlohmann::json j = tracker_params_json(o.hearing);
    j["bpm"] = o.bpm ? nlohmann::json(*o.bpm) : nlohmann::json(nullptr);
    return j;
}

// A BPM as a person writes it: at most two decimals, no trailing zeros (65, 130.04).
std::string bpm_text(double bpm) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", std::round(bpm * 100) / 100);
    std::string t = buf;
    while (!t.empty() && t.back() == '0') t.pop_back();
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
}

// "given 65 BPM is half the heard 130.04 BPM": the relation read from the given value.
std::string check_message(const audio::BpmCheck& c) {
    const std::string given = "given " + bpm_text(c.manual_bpm) + " BPM";
    if (c.estimated_bpm <= 0) return given + ": no tempo heard in the music";
    const std::string heard = "the heard " + bpm_text(c.estimated_bpm) + " BPM";
    switch (c.relation) {
        case audio::BpmRelation::Double:  // heard = 2 x given
            return given + " is half " + heard + " (relation double)";
        case audio::BpmRelation::Half:
            return given + " is double " + heard + " (relation half)";
        case audio::BpmRelation::ThreeHalves:  // heard = 3/2 x given
            return given + " is two thirds of " + heard + " (relation three_halves)";
        case audio::BpmRelation::TwoThirds:
            return given + " is three halves of " + heard + " (relation two_thirds)";
        case audio::BpmRelation::Same:
            return given + " agrees with " + heard;
        case audio::BpmRelation::Other:
            break;
    }
    return given + " does not match " + heard + " (ratio " + bpm_text(c.ratio) +
           ", relation other)";
}

// The grid seen in the dancer; --check-bpm and --first-downbeat apply as to a song.
int run_motion_beats(const BeatsOptions& o) {
    if (!o.song.empty()) throw CLI::ValidationError("--mocap", "give a song or --mocap, not both");
    if (o.bpm) throw CLI::ValidationError("--bpm", "not available with --mocap (use --min-bpm/--max-bpm)");
    if (o.tracker != "choreoseg") throw CLI::ValidationError("--tracker", "not available with --mocap");
    motion::MotionGridParams params = o.motion;
    if (o.min_bpm_given) params.min_bpm = o.hearing.min_bpm;
    if (o.max_bpm_given) params.max_bpm = o.hearing.max_bpm;
    if (params.min_bpm >= params.max_bpm) throw CLI::ValidationError("--min-bpm", "must be below --max-bpm");
    const auto t = pipeline::read_take(o.mocap);
    pipeline::GridFromMotion spec{&t.take.motion, &t.body_map, &t.features, params, o.first_downbeat};
    spec.params.meter = o.meter;
    const auto seen = pipeline::grid_for(spec);
    const motion::MotionGrid& mg = *seen.motion;
    if (!mg.grid.tempo)
        std::cerr << "choreoseg beats: " << o.mocap.path << ": no beat in the motion (" << mg.no_beat_reason << ")\n";
    std::optional<audio::BpmCheck> check;
    if (o.check_bpm)
        check = audio::check_bpm(*o.check_bpm, mg.grid.tempo ? mg.grid.tempo->bpm : 0.0, o.bpm_tolerance_pct);
    std::string text;
    const std::string format = o.format.empty() ? default_format(o.output) : o.format;
    if (format == "beats") {
        text = grid_to_beats_text(mg.grid);
    } else if (format == "labels") {
        text = grid_to_labels_text(mg.grid);
    } else {
        auto j = motion_grid_to_json(mg, t.description);
        if (check) j["check_bpm"] = bpm_check_to_json(*check);
        text = format == "text" ? grid_text(rounded_for_output(j)) : json_output_text(j);
    }
    write_output(o.output, text);
    if (check && !check->agrees) {
        std::cerr << "choreoseg beats: " << o.mocap.path << ": " << check_message(*check) << "\n";
        return kExitCheckFailed;
    }
    return kExitOk;
}

int run_beats(const BeatsOptions& o) {
    if (!o.mocap.path.empty()) return run_motion_beats(o);
    if (o.song.empty()) throw CLI::ValidationError("song", "give a song (or --mocap TAKE)");
    require_readable_file(o.song);
    audio::AnalysisOptions ao = o.hearing;
    ao.bpm = o.bpm;
    ao.meter = o.meter;
    ao.first_downbeat_s = o.first_downbeat;
    ao.tracker = pipeline::parse_tracker(o.tracker).value_or(audio::Tracker::Choreoseg);
    ao.beat_model = o.beat_model;
    ao.tempo_model = o.tempo_model;
    if (!o.bar_phase.empty())
        ao.bar_phase = o.bar_phase == "learned" ? audio::BarPhase::Learned : audio::BarPhase::Rule;
    ao.bar_model = o.bar_model;
    if (!o.bar_model.empty() && ao.bar_phase != audio::BarPhase::Learned)
        throw CLI::ValidationError("--bar-model", "needs --bar-phase learned");
    if (!o.beat_model.empty() && o.tracker == "aubio")
        throw CLI::ValidationError("--beat-model", "not used by --tracker aubio");
    if (ao.min_bpm >= ao.max_bpm) throw CLI::ValidationError("--min-bpm", "must be below --max-bpm");
    const auto a = pipeline::grid_for(pipeline::GridFromAudio{o.song, ao});
    for (const auto& w : a.warnings) std::cerr << "choreoseg beats: " << w << "\n";

    std::optional<audio::BpmCheck> check;
    if (o.check_bpm) {
        // The check compares with the tempo heard freely, not one held near --bpm.
        double est = a.grid.tempo ? a.grid.tempo->bpm : 0.0;
        auto levels = a.tempo_levels;
        if (o.bpm) {
            auto free = ao;
            free.bpm.reset();
            const auto heard = pipeline::grid_for(pipeline::GridFromAudio{o.song, free});
            est = heard.grid.tempo ? heard.grid.tempo->bpm : 0.0;
            levels = heard.tempo_levels;
        }
        check = audio::check_bpm(*o.check_bpm, est, o.bpm_tolerance_pct, levels);
    }
    std::string text;
    const std::string format = o.format.empty() ? default_format(o.output) : o.format;
    if (format == "text") {
        text = grid_text(rounded_for_output(heard_grid_json(a)));
    } else if (format == "beats") {
        text = grid_to_beats_text(a.grid);
    } else if (format == "labels") {
        text = grid_to_labels_text(a.grid);
    } else {
        auto j = heard_grid_json(a);
        if (check) j["check_bpm"] = bpm_check_to_json(*check);
        j["parameters"] = parameters_json(o);
        if (a.evidence) {
            auto r4 = [](double v) { return std::round(v * 1e4) / 1e4; };
            const auto& e = *a.evidence;
            j["evidence"] = {{"periodicity", e.periodicity ? nlohmann::json(r4(*e.periodicity))
                                                           : nlohmann::json(nullptr)},
                             {"onset_flux", r4(e.onset_flux)},
                             {"flux_peakiness", r4(e.flux_peakiness)}};
        }
        text = json_output_text(j);
    }
    write_output(o.output, text);
    if (check && !check->agrees) {
        std::cerr << "choreoseg beats: " << o.song << ": " << check_message(*check) << "\n";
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
                    "The grid from a dancer instead of a song: mocap file (" + motion::mocap_format_descriptions() + ")");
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
    cmd->add_option("--follow-window-beats", opts->motion.follow_half_window_beats,
                    "With --mocap: beats follow the dancer's phase within +-this many beats (0 = one constant grid)")
        ->check(CLI::Range(0.0, 64.0))
        ->capture_default_str();
    cmd->add_option("--waltz-one-after-peak-beats", opts->motion.triple_one_after_bar_peak_beats,
                    "With --mocap, meter 3: count one this many beats after the bar's effort peak (<0: where the dancing starts)")
        ->check(CLI::Range(-1.0, 3.0))
        ->capture_default_str();
    cmd->add_option("--count-one-min-repetition-z", opts->motion.duple_one_min_repetition_z,
                    "With --mocap, meter 4: count one on the beat of the bar where repeated figures begin when its "
                    "z-score reaches this (0: where the dancing starts)")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->add_option(
           "--format", opts->format,
           "Output format: json, text (a summary), beats (time<TAB>bar position), labels (Audacity); "
           "default text on a terminal, json otherwise")
        ->check(CLI::IsMember({"json", "text", "beats", "labels"}));
    cmd->add_option("--tracker", opts->tracker, "Beat tracker: " + pipeline::tracker_help())
        ->check(CLI::IsMember(pipeline::tracker_choices(false)));
    cmd->add_option("--beat-model", opts->beat_model,
                    "Beat-network weights file to use instead of the shipped model (--tracker net, "
                    "--beat-net-weight)");
    cmd->add_option("--tempo-model", opts->tempo_model,
                    "Tempo-level (octave, 3:2) weights file to use instead of the shipped ones "
                    "(tools/train/fit_tempo_level.py)");
    cmd->add_option("--bar-phase", opts->bar_phase,
                    std::string("Meter and first downbeat from the hand-weighted cues (rule) or their learned "
                                "score (learned); default ") +
                        (audio::kDefaultBarPhase == audio::BarPhase::Learned ? "learned" : "rule"))
        ->check(CLI::IsMember({"rule", "learned"}));
    cmd->add_option("--bar-model", opts->bar_model,
                    "Bar-phase weights file to use instead of the shipped ones (tools/train/fit_bar_phase.py)");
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
    add_tracker_param_options(cmd, opts->hearing);
    // The dancer's tempo range differs from the song's: say so beside the song's default.
    const motion::MotionGridParams dancer;
    for (const auto& [flag, bpm] : {std::pair{"--min-bpm", dancer.min_bpm}, std::pair{"--max-bpm", dancer.max_bpm}}) {
        CLI::Option* o = cmd->get_option(flag);
        o->description(o->get_description() + " (with --mocap default " + shortest_number_text(bpm) + ")");
    }
    cmd->callback([opts, cmd, &selected] {
        opts->min_bpm_given = cmd->count("--min-bpm") > 0;
        opts->max_bpm_given = cmd->count("--max-bpm") > 0;
        selected = [opts] { return run_beats(*opts); };
    });
}

}  // namespace choreoseg::cli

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
    std::string beat_model;  // --tracker net: weights file instead of the shipped ones
    std::string tempo_model;  // tempo-level weights file instead of the shipped ones
    // Unset: the song's range (audio::AnalysisOptions) or the dancer's (motion::MotionGridParams).
    std::optional<double> min_bpm, max_bpm;
    std::optional<double> bpm, check_bpm, first_downbeat;
    std::optional<int> meter;
    double bpm_tolerance_pct = 2.0;  // a manual BPM within 2% of the heard one agrees
    pipeline::MocapSource mocap;     // --mocap: the grid from the dancer instead of the song
    motion::MotionGridParams motion;  // --tempo-prior, --tempo-prior-width
    audio::TrackerTunables tunables;
};

// The settings that shaped this grid, so a result can be reproduced (and the accuracy
// script's cross-validation can tell its cached runs apart).
nlohmann::json parameters_json(const BeatsOptions& o) {
    nlohmann::json j;
    const audio::AnalysisOptions song;
    j["min_bpm"] = o.min_bpm.value_or(song.min_bpm);
    j["max_bpm"] = o.max_bpm.value_or(song.max_bpm);
    j["bpm"] = o.bpm ? nlohmann::json(*o.bpm) : nlohmann::json(nullptr);
    j["novelty_smooth_s"] = o.tunables.novelty_smooth_s;
    j["tempo_prior_center_bpm"] = o.tunables.tempo_prior_center_bpm;
    j["tempo_prior_width_octaves"] = o.tunables.tempo_prior_width_octaves;
    j["min_periodicity"] = o.tunables.min_periodicity;
    j["min_onset_flux"] = o.tunables.min_onset_flux;
    j["min_flux_peakiness"] = o.tunables.min_flux_peakiness;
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
    if (o.min_bpm.value_or(o.motion.min_bpm) >= o.max_bpm.value_or(o.motion.max_bpm))
        throw CLI::ValidationError("--min-bpm", "must be below --max-bpm");
    const auto t = pipeline::read_take(o.mocap);
    pipeline::GridFromMotion spec{&t.take.motion, &t.body_map, &t.features, o.motion, o.first_downbeat};
    spec.params.min_bpm = o.min_bpm.value_or(spec.params.min_bpm);
    spec.params.max_bpm = o.max_bpm.value_or(spec.params.max_bpm);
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
    audio::AnalysisOptions ao;
    ao.min_bpm = o.min_bpm.value_or(ao.min_bpm);
    ao.max_bpm = o.max_bpm.value_or(ao.max_bpm);
    ao.bpm = o.bpm;
    ao.meter = o.meter;
    ao.first_downbeat_s = o.first_downbeat;
    ao.tracker = pipeline::parse_tracker(o.tracker).value_or(audio::Tracker::Choreoseg);
    ao.beat_model = o.beat_model;
    ao.tempo_model = o.tempo_model;
    if (!o.beat_model.empty() && o.tracker != "net")
        throw CLI::ValidationError("--beat-model", "needs --tracker net");
    ao.tunables = o.tunables;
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
    cmd->add_option("--follow-window-beats", opts->motion.follow_half_window_beats,
                    "With --mocap: beats follow the dancer's phase within +-this many beats (0 = one constant grid)")
        ->check(CLI::Range(0.0, 64.0))
        ->capture_default_str();
    cmd->add_option("--waltz-one-after-peak-beats", opts->motion.triple_one_after_bar_peak_beats,
                    "With --mocap, meter 3: count one this many beats after the bar's effort peak (<0: where the dancing starts)")
        ->check(CLI::Range(-1.0, 3.0))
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
                    "--tracker net: weights file to use instead of the shipped model");
    cmd->add_option("--tempo-model", opts->tempo_model,
                    "Tempo-level (octave, 3:2) weights file to use instead of the shipped ones "
                    "(tools/train/fit_tempo_level.py)");
    cmd->add_option("--min-bpm", opts->min_bpm, "Slowest tempo considered (default 50 for a song, 60 for --mocap)")
        ->check(number_in(10.0, 1000.0));
    cmd->add_option("--max-bpm", opts->max_bpm, "Fastest tempo considered (default 250 for a song, 200 for --mocap)")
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
    auto& t = opts->tunables;
    cmd->add_option("--novelty-smooth-s", t.novelty_smooth_s,
                    "Smoothing of the onset curve in seconds (standard deviation; 0 none)")
        ->check(number_in(0.0, 1.0));
    cmd->add_option("--tempo-prior-center-bpm", t.tempo_prior_center_bpm,
                    "Centre of the tempo prior (default " +
                        std::to_string(static_cast<int>(t.tempo_prior_center_bpm)) + ")")
        ->check(number_in(10.0, 1000.0));
    cmd->add_option("--tempo-prior-width-octaves", t.tempo_prior_width_octaves,
                    "Width (standard deviation) of the tempo prior in octaves")
        ->check(number_in(0.05, 10.0));
    cmd->add_option("--min-periodicity", t.min_periodicity,
                    "No beat below this onset periodicity (-1..1; -1 never)")
        ->check(number_in(-1.0, 0.99));
    cmd->add_option("--min-onset-flux", t.min_onset_flux,
                    "No beat below this onset spectral flux (a held sound; 0 never)")
        ->check(number_in(0.0, 1000.0));
    cmd->add_option("--min-flux-peakiness", t.min_flux_peakiness,
                    "No beat when flux peaks are under this x its median (noise; 0 never)")
        ->check(number_in(0.0, 1000.0));
    cmd->callback([opts, &selected] { selected = [opts] { return run_beats(*opts); }; });
}

}  // namespace choreoseg::cli

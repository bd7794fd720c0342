// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats SONG`: the beat grid heard from the music (issue 3).
#include <iostream>
#include <memory>
#include <optional>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/audio/bpm_check.h"
#include "choreoseg/commands.h"
#include "choreoseg/grid_json.h"

namespace choreoseg::cli {

namespace {
struct BeatsOptions {
    std::string song;
    std::string output;
    std::string format = "json";
    std::string tracker = "choreoseg";
    std::string beat_model;  // --tracker net: weights file instead of the shipped ones
    double min_bpm = 60, max_bpm = 200;
    std::optional<double> bpm, check_bpm, first_downbeat;
    std::optional<int> meter;
    double bpm_tolerance_pct = 2.0;  // a manual BPM within 2% of the heard one agrees
};

int run_beats(const BeatsOptions& o) {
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
    if (o.format == "beats") {
        text = grid_to_beats_text(a.grid);
    } else if (o.format == "labels") {
        text = grid_to_labels_text(a.grid);
    } else {
        auto j = grid_to_json(a, o.tracker.c_str());
        if (check) j["check_bpm"] = bpm_check_to_json(*check);
        text = j.dump(2) + "\n";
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
    cmd->add_option("song", opts->song, "Audio file (WAV, FLAC, OGG, MP3)")->required();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->add_option(
           "--format", opts->format,
           "Output format: json (default), beats (time<TAB>bar position), labels (Audacity)")
        ->check(CLI::IsMember({"json", "beats", "labels"}));
    cmd->add_option("--tracker", opts->tracker,
                    "Beat tracker: choreoseg (default), net (learned activation) or aubio "
                    "(reference)")
        ->check(CLI::IsMember({"choreoseg", "net", "aubio"}));
    cmd->add_option("--beat-model", opts->beat_model,
                    "--tracker net: weights file to use instead of the shipped model");
    cmd->add_option("--min-bpm", opts->min_bpm, "Slowest tempo considered (default 60)")
        ->check(CLI::Range(10.0, 1000.0));
    cmd->add_option("--max-bpm", opts->max_bpm, "Fastest tempo considered (default 200)")
        ->check(CLI::Range(10.0, 1000.0));
    cmd->add_option("--bpm", opts->bpm, "Track beats with the tempo held near this BPM")
        ->check(CLI::Range(10.0, 1000.0));
    cmd->add_option("--check-bpm", opts->check_bpm,
                    "Compare this manual BPM with the heard one; exit 3 if they disagree")
        ->check(CLI::Range(1.0, 10000.0));
    cmd->add_option("--bpm-tolerance", opts->bpm_tolerance_pct,
                    "Tolerance of --check-bpm in percent (default 2)")
        ->check(CLI::Range(0.0, 50.0));
    cmd->add_option("--meter", opts->meter,
                    "Beats per bar (default: decided from the music, 3 or 4)")
        ->check(CLI::Range(1, 16));
    cmd->add_option("--first-downbeat", opts->first_downbeat,
                    "Time (s) of a downbeat that starts an 8-count")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([opts, &selected] { selected = [opts] { return run_beats(*opts); }; });
}

}  // namespace choreoseg::cli

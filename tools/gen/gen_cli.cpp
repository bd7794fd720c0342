// SPDX-License-Identifier: GPL-3.0-or-later
// choreoseg-gen's command line, in the library so tests run it in-process.
#include "gen/gen_cli.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "gen/music_corpus.h"
#include "gen/music_synth.h"
#include "gen/sample.h"
#include "gen/sample_set.h"

namespace {
constexpr int kExitInputError = 1;
constexpr int kExitUsageError = 2;

using choreoseg::gen::DrumPattern;

const std::map<std::string, DrumPattern> kPatterns = {
    {"rock", DrumPattern::rock},
    {"four_on_floor", DrumPattern::four_on_floor},
    {"syncopated", DrumPattern::syncopated},
    {"backbeat_heavy", DrumPattern::backbeat_heavy},
    {"waltz", DrumPattern::waltz},
};
}  // namespace

namespace choreoseg::gen {

int gen_main(int argc, const char* const* argv) {
    namespace gen = choreoseg::gen;
    CLI::App app{"choreoseg-gen: synthetic music and dance with exact ground truth."};
    app.require_subcommand(1);
    std::function<int()> run;

    // music-corpus
    auto* corpus =
        app.add_subcommand("music-corpus", "Write the synthetic beat-tracking dev corpus");
    std::string corpus_out;
    gen::CorpusOptions copt;
    corpus->add_option("--out", corpus_out, "Output directory (created)")->required();
    corpus->add_option("--seed", copt.seed, "Seed: same seed, same files")->capture_default_str();
    corpus->add_option("--sample-rate", copt.sample_rate, "Sample rate (Hz)")
        ->capture_default_str()
        ->check(CLI::Range(8000, 192000));
    corpus->callback([&] {
        run = [&] {
            const std::size_t n = gen::write_music_corpus(corpus_out, copt);
            std::cerr << "choreoseg-gen: wrote " << n << " pieces to " << corpus_out << "\n";
            return 0;
        };
    });

    // music: one piece
    auto* music =
        app.add_subcommand("music", "Write one synthetic piece (NAME.wav, NAME.beats, NAME.json)");
    std::string music_out;
    gen::MusicSpec ms;
    double bpm = 120.0;
    std::optional<double> ramp_to, step_to, step_at, snr;
    double ramp_start = 0.0;
    std::optional<double> ramp_end;
    std::string pattern = "rock";
    bool no_downbeat_accent = false, no_phrase_accent = false, no_bass = false;
    music->add_option("--out", music_out, "Output directory (created)")->required();
    music->add_option("--name", ms.name, "File stem")->capture_default_str();
    music->add_option("--bpm", bpm, "Tempo (or the start tempo of a ramp/step)")
        ->capture_default_str()
        ->check(CLI::Range(20.0, 400.0));
    music->add_option("--ramp-to", ramp_to, "Ramp linearly to this tempo")
        ->check(CLI::Range(20.0, 400.0));
    music->add_option("--ramp-start", ramp_start, "Ramp start (s)")->capture_default_str();
    music->add_option("--ramp-end", ramp_end, "Ramp end (s; default: duration - tail)");
    music->add_option("--step-to", step_to, "Jump to this tempo at --step-at")
        ->check(CLI::Range(20.0, 400.0));
    music->add_option("--step-at", step_at, "Time of the tempo step (s)");
    music->add_option("--meter", ms.meter, "Beats per bar")
        ->capture_default_str()
        ->check(CLI::Range(2, 7));
    music->add_option("--pattern", pattern, "rock|four_on_floor|syncopated|backbeat_heavy|waltz")
        ->capture_default_str()
        ->check(CLI::IsMember({"rock", "four_on_floor", "syncopated", "backbeat_heavy", "waltz"}));
    music->add_option("--swing", ms.swing, "Off-beat eighth position (0.5 straight .. 0.8)")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 0.8));
    music->add_option("--duration", ms.duration_s, "Length (s)")
        ->capture_default_str()
        ->check(CLI::Range(2.0, 3600.0));
    music->add_option("--first-beat", ms.first_beat_s, "Time of the first beat (s); silence before")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    music->add_option("--pickup", ms.pickup_beats, "Beats before the first downbeat")
        ->capture_default_str();
    music
        ->add_option("--eight-count-phase", ms.eight_count_phase,
                     "0: first downbeat starts an 8-count; 1: second")
        ->capture_default_str()
        ->check(CLI::Range(0, 1));
    music->add_option("--snr-db", snr, "Add white noise at this SNR (dB)");
    music->add_flag("--chord-pad", ms.chord_pad, "Add a pad whose harmony changes on bar lines");
    music->add_flag("--no-downbeat-accent", no_downbeat_accent, "Kicks equal on every beat");
    music->add_flag("--no-phrase-accent", no_phrase_accent, "No crash/fill on 8-count starts");
    music->add_flag("--no-bass", no_bass, "Drums only");
    music->add_option("--sample-rate", ms.sample_rate, "Sample rate (Hz)")
        ->capture_default_str()
        ->check(CLI::Range(8000, 192000));
    music->add_option("--channels", ms.channels, "Channels")
        ->capture_default_str()
        ->check(CLI::Range(1, 8));
    music->add_option("--seed", ms.seed, "Seed")->capture_default_str();
    music->callback([&] {
        run = [&] {
            ms.pattern = kPatterns.at(pattern);
            ms.downbeat_accent = !no_downbeat_accent;
            ms.phrase_accent = !no_phrase_accent;
            ms.bass = !no_bass;
            ms.snr_db = snr;
            if (ramp_to && step_to)
                throw CLI::ValidationError("--ramp-to and --step-to exclude each other");
            if (step_to && !step_at) throw CLI::ValidationError("--step-to needs --step-at");
            if (ramp_to) {
                ms.tempo = gen::TempoCurve::ramp(bpm, *ramp_to, ramp_start,
                                                 ramp_end.value_or(ms.duration_s - ms.tail_s));
            } else if (step_to) {
                ms.tempo = gen::TempoCurve::step(bpm, *step_to, *step_at);
            } else {
                ms.tempo = gen::TempoCurve::constant(bpm);
            }
            std::filesystem::create_directories(music_out);
            gen::write_piece(music_out, ms.name, gen::render_music(ms));
            return 0;
        };
    });

    // sample: the bundled dance + song + truth
    auto* sample = app.add_subcommand(
        "sample", "Write the procedural dance sample (dance.bvh, song.wav, truth.json)");
    std::string sample_out;
    gen::SampleOptions so;
    sample->add_option("--out", sample_out, "Output directory (created)")->required();
    sample->add_option("--bpm", so.bpm, "Tempo of song and dance")
        ->capture_default_str()
        ->check(CLI::Range(60.0, 180.0));
    sample->add_option("--fps", so.fps, "Mocap frame rate")
        ->capture_default_str()
        ->check(CLI::Range(30.0, 120.0));
    sample->add_option("--seed", so.seed, "Seed of the choreography and the song")
        ->capture_default_str();
    sample->add_option("--offset", so.offset_s, "Audio time of mocap frame 0 (s)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 60.0));
    sample
        ->add_option("--first-beat", so.first_beat_s, "Audio time of the first beat (s); >= offset")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 60.0));
    sample->add_option("--eight-counts", so.eight_counts, "Length of the dance in 8-counts")
        ->capture_default_str()
        ->check(CLI::Range(2, 64));
    sample->add_option("--sample-rate", so.sample_rate, "Song sample rate (Hz)")
        ->capture_default_str()
        ->check(CLI::Range(8000, 192000));
    sample->callback([&] {
        run = [&] {
            gen::write_sample(sample_out, gen::make_sample(so));
            std::cerr << "choreoseg-gen: wrote the sample to " << sample_out << "\n";
            return 0;
        };
    });

    // sample-set: many varied samples
    auto* set = app.add_subcommand(
        "sample-set", "Write COUNT varied samples (bpm, fps, offset, seed) and an index");
    std::string set_out;
    gen::SampleSetOptions sso;
    set->add_option("--out", set_out, "Output directory (created)")->required();
    set->add_option("--count", sso.count, "Number of samples")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    set->add_option("--seed", sso.seed, "Seed of the set")->capture_default_str();
    set->add_option("--eight-counts", sso.eight_counts,
                    "Length of every dance (default: varied 4..8)")
        ->check(CLI::Range(2, 64));
    set->callback([&] {
        run = [&] {
            gen::write_sample_set(set_out, sso);
            std::cerr << "choreoseg-gen: wrote " << sso.count << " samples to " << set_out << "\n";
            return 0;
        };
    });

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitUsageError;
    }
    if (!run) return kExitUsageError;
    try {
        return run();
    } catch (const CLI::ParseError& e) {
        std::cerr << "choreoseg-gen: " << e.what() << "\n";
        return kExitUsageError;
    } catch (const std::invalid_argument& e) {
        std::cerr << "choreoseg-gen: " << e.what() << "\n";
        return kExitUsageError;
    } catch (const std::exception& e) {
        std::cerr << "choreoseg-gen: " << e.what() << "\n";
        return kExitInputError;
    }
}

}  // namespace choreoseg::gen

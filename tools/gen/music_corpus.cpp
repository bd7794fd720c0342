// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/music_corpus.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "gen/music_truth.h"
#include "gen/rng.h"
#include "gen/wav_io.h"

namespace choreoseg::gen {

namespace {
// Piece lengths: long enough for several 8-counts and the 5 s that beat metrics skip.
constexpr double kMinDurationS = 20.0;
constexpr double kMaxDurationS = 30.0;
constexpr double kBeatlessDurationS = 20.0;

MusicSpec base(const std::string& name, double bpm, DrumPattern p, Rng& rng,
               const CorpusOptions& opt) {
    MusicSpec s;
    s.name = name;
    s.sample_rate = opt.sample_rate;
    s.duration_s = std::round(rng.uniform(kMinDurationS, kMaxDurationS) * 10.0) / 10.0;
    // Jitter the tempo a little so corpora from different seeds differ.
    s.tempo = TempoCurve::constant(std::round(bpm * rng.uniform(0.97, 1.03) * 10.0) / 10.0);
    s.pattern = p;
    s.first_beat_s = std::round(rng.uniform(0.3, 1.2) * 1000.0) / 1000.0;
    s.eight_count_phase = rng.integer(0, 1);
    s.seed = opt.seed * 1000003ULL + static_cast<std::uint64_t>(rng.integer(0, 1 << 30));
    return s;
}
}  // namespace

std::vector<CorpusEntry> music_corpus_entries(const CorpusOptions& opt) {
    Rng rng(opt.seed);
    std::vector<CorpusEntry> e;
    auto add = [&](MusicSpec s) { e.push_back({s.name, false, s, BeatlessKind::silence}); };

    add(base("rock_120", 120, DrumPattern::rock, rng, opt));
    {
        auto s = base("house_128", 128, DrumPattern::four_on_floor, rng, opt);
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("hiphop_swing_88", 88, DrumPattern::rock, rng, opt);
        s.swing = 0.62;
        add(s);
    }
    {
        auto s = base("jazz_swing_104", 104, DrumPattern::syncopated, rng, opt);
        s.swing = 2.0 / 3.0;
        add(s);
    }
    {
        auto s = base("fast_168", 168, DrumPattern::rock, rng, opt);
        add(s);
    }
    {
        auto s = base("slow_72", 72, DrumPattern::four_on_floor, rng, opt);
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("syncopated_110", 110, DrumPattern::syncopated, rng, opt);
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("backbeat_trap_96", 96, DrumPattern::backbeat_heavy, rng, opt);
        add(s);
    }
    {
        auto s = base("backbeat_trap_140", 140, DrumPattern::backbeat_heavy, rng, opt);
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("waltz_3_4_90", 90, DrumPattern::waltz, rng, opt);
        s.meter = 3;
        add(s);
    }
    {
        auto s = base("waltz_3_4_150", 150, DrumPattern::waltz, rng, opt);
        s.meter = 3;
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("ramp_100_to_130", 100, DrumPattern::rock, rng, opt);
        s.tempo = TempoCurve::ramp(100.0, 130.0, 4.0, s.duration_s - 4.0);
        add(s);
    }
    {
        auto s = base("step_124_to_96", 124, DrumPattern::four_on_floor, rng, opt);
        s.tempo = TempoCurve::step(124.0, 96.0, std::round(s.duration_s * 0.5 * 10.0) / 10.0);
        add(s);
    }
    {
        auto s = base("leading_silence_115", 115, DrumPattern::rock, rng, opt);
        s.first_beat_s = 4.0 + rng.uniform(0, 1);
        add(s);
    }
    {
        auto s = base("noisy_snr6_125", 125, DrumPattern::four_on_floor, rng, opt);
        s.snr_db = 6.0;
        add(s);
    }
    {
        auto s = base("pickup_stereo_105", 105, DrumPattern::syncopated, rng, opt);
        s.pickup_beats = 1 + rng.integer(0, 2);
        s.channels = 2;
        s.chord_pad = true;
        add(s);
    }
    {
        auto s = base("no_accents_132", 132, DrumPattern::rock, rng, opt);
        s.downbeat_accent = false;
        s.phrase_accent = false;
        add(s);
    }

    for (BeatlessKind k :
         {BeatlessKind::silence, BeatlessKind::pink_noise, BeatlessKind::sustained_chord}) {
        CorpusEntry b;
        b.name = std::string("beatless_") + beatless_kind_name(k);
        b.beatless = true;
        b.kind = k;
        e.push_back(b);
    }
    return e;
}

void write_piece(const std::string& dir, const std::string& name, const RenderedMusic& music) {
    const std::filesystem::path d(dir);
    write_wav_pcm16((d / (name + ".wav")).string(), music.samples, music.truth.sample_rate,
                    music.truth.channels);
    write_text_file((d / (name + ".beats")).string(), beats_file_text(music.truth.grid));
    write_text_file((d / (name + ".json")).string(),
                    truth_json(music.truth, name + ".wav").dump(2) + "\n");
}

std::size_t write_music_corpus(const std::string& dir, const CorpusOptions& opt) {
    std::filesystem::create_directories(dir);
    nlohmann::json index{{"seed", opt.seed}, {"pieces", nlohmann::json::array()}};
    const auto entries = music_corpus_entries(opt);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const CorpusEntry& e = entries[i];
        const RenderedMusic m = e.beatless
                                    ? render_beatless(e.kind, e.name, kBeatlessDurationS,
                                                      opt.sample_rate, 1, opt.seed * 7919ULL + i)
                                    : render_music(e.spec);
        write_piece(dir, e.name, m);
        index["pieces"].push_back({{"name", e.name},
                                   {"wav", e.name + ".wav"},
                                   {"beats", e.name + ".beats"},
                                   {"truth", e.name + ".json"},
                                   {"has_beats", !m.truth.grid.beats.empty()},
                                   {"phrase_accent", e.beatless ? false : e.spec.phrase_accent},
                                   {"description", m.truth.description}});
    }
    write_text_file((std::filesystem::path(dir) / "index.json").string(), index.dump(2) + "\n");
    return entries.size();
}

}  // namespace choreoseg::gen

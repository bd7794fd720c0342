// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/music_synth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "gen/drum_patterns.h"
#include "gen/rng.h"
#include "gen/voices.h"

namespace choreoseg::gen {

namespace {
// Peak of every rendered file: -1 dBFS leaves room for 16-bit rounding without clipping.
constexpr double kPeakLevel = 0.89;
// How much quieter a non-downbeat kick is when downbeats are accented.
constexpr double kOffDownbeatKickScale = 0.75;
constexpr double kCrashGain = 0.45;
constexpr double kBassGain = 0.55;
constexpr double kPadGain = 0.22;
// Pad attack: slow enough not to add onsets of its own, fast enough to be heard per bar.
constexpr double kPadAttackS = 0.15;
constexpr double kBassNoteBeats = 0.9;  // notes end just before the next beat: each onset is clean
// Stereo: hats and crash sit off-centre, as in a mix.
constexpr double kSideLeft = 0.8;
constexpr double kSideRight = 1.2;

struct Chord {
    int offset;  // semitones above the key root
    bool minor;
};
// Four-bar progressions, picked by seed: the harmony changes on every bar line.
constexpr std::array<std::array<Chord, 4>, 4> kProgressions = {{
    {{{0, false}, {7, false}, {9, true}, {5, false}}},
    {{{0, false}, {5, false}, {7, false}, {5, false}}},
    {{{9, true}, {5, false}, {0, false}, {7, false}}},
    {{{0, true}, {8, false}, {3, false}, {10, false}}},
}};

void check(const MusicSpec& s) {
    if (s.sample_rate < 8000) throw std::invalid_argument("sample rate must be >= 8000 Hz");
    if (s.channels < 1 || s.channels > 8) throw std::invalid_argument("channels must be 1..8");
    if (s.duration_s <= 0.0) throw std::invalid_argument("duration must be positive");
    if (s.meter < 2 || s.meter > 7) throw std::invalid_argument("meter must be 2..7");
    if (s.pickup_beats < 0 || s.pickup_beats >= s.meter)
        throw std::invalid_argument("pickup_beats must be in 0 .. meter-1");
    if (s.eight_count_phase < 0 || s.eight_count_phase > 1)
        throw std::invalid_argument("eight_count_phase must be 0 or 1");
    if (s.swing < 0.5 || s.swing > 0.8) throw std::invalid_argument("swing must be in 0.5 .. 0.8");
    if (s.first_beat_s < 0.0) throw std::invalid_argument("first beat must not be negative");
}

double median_bpm(const std::vector<double>& beats) {
    std::vector<double> iv;
    for (std::size_t i = 1; i < beats.size(); ++i) iv.push_back(beats[i] - beats[i - 1]);
    if (iv.empty()) return 0.0;
    std::nth_element(iv.begin(), iv.begin() + static_cast<long>(iv.size() / 2), iv.end());
    return 60.0 / iv[iv.size() / 2];
}

std::vector<float> mix_down(const MonoBuffer& centre, const MonoBuffer& side, int channels) {
    const std::size_t n = centre.samples().size();
    std::vector<float> out(n * static_cast<std::size_t>(channels));
    double peak = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < channels; ++c) {
            const double side_gain = channels == 1 ? 1.0 : (c % 2 == 0 ? kSideLeft : kSideRight);
            peak = std::max(peak, std::abs(centre.samples()[i] + side_gain * side.samples()[i]));
        }
    }
    const double scale = peak > 0.0 ? kPeakLevel / peak : 1.0;
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < channels; ++c) {
            const double side_gain = channels == 1 ? 1.0 : (c % 2 == 0 ? kSideLeft : kSideRight);
            out[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
                static_cast<float>(scale * (centre.samples()[i] + side_gain * side.samples()[i]));
        }
    }
    return out;
}

void add_noise_at_snr(MonoBuffer& centre, const MonoBuffer& side, double snr_db, Rng& rng) {
    double energy = 0.0;
    for (std::size_t i = 0; i < centre.samples().size(); ++i) {
        const double v = centre.samples()[i] + side.samples()[i];
        energy += v * v;
    }
    const double rms = std::sqrt(energy / std::max<std::size_t>(1, centre.samples().size()));
    const double noise_rms = rms / std::pow(10.0, snr_db / 20.0);
    for (double& v : centre.samples()) v += noise_rms * rng.gaussian();
}
}  // namespace

audio::BeatGrid grid_for(const MusicSpec& spec) {
    check(spec);
    audio::BeatGrid g;
    g.meter = spec.meter;
    g.beats = beat_times(spec.tempo, spec.first_beat_s, spec.duration_s - spec.tail_s);
    if (g.beats.size() < 2) throw std::invalid_argument("piece too short for two beats");
    g.tempo = audio::Tempo{median_bpm(g.beats), 1.0};
    audio::assign_downbeats(g, static_cast<std::size_t>(spec.pickup_beats));
    audio::assign_eight_counts(g, static_cast<std::size_t>(spec.eight_count_phase));
    g.validate();
    return g;
}

RenderedMusic render_music(const MusicSpec& spec) {
    const audio::BeatGrid grid = grid_for(spec);
    Rng rng(spec.seed);
    MonoBuffer centre(spec.sample_rate, spec.duration_s);
    MonoBuffer side(spec.sample_rate, spec.duration_s);

    const auto& beats = grid.beats;
    const std::size_t n = beats.size();
    const int key_root_midi = 28 + rng.integer(0, 11);  // E1 .. D#2: a bass register
    const auto& progression = kProgressions[static_cast<std::size_t>(rng.integer(0, 3))];
    const std::vector<DrumHit> hits = bar_hits(spec.pattern, spec.meter);

    std::vector<bool> is_downbeat(n, false), is_eight(n, false);
    for (std::size_t i : grid.downbeat_indices) is_downbeat[i] = true;
    for (std::size_t i : grid.eight_count_indices) is_eight[i] = true;

    auto period_at = [&](std::size_t k) {
        return k + 1 < n ? beats[k + 1] - beats[k] : beats[k] - beats[k - 1];
    };
    auto time_at = [&](std::size_t k, double frac) {
        return beats[k] + swung(frac, spec.swing) * period_at(k);
    };

    for (std::size_t k = 0; k < n; ++k) {
        const long rel = static_cast<long>(k) - spec.pickup_beats;
        const long meter = spec.meter;
        const int pos = static_cast<int>(((rel % meter) + meter) % meter);
        const long bar = rel >= 0 ? rel / meter : -1;
        const double period = period_at(k);

        for (const DrumHit& h : hits) {
            if (h.beat_in_bar != pos) continue;
            if (h.frac > 0.0 && k + 1 >= n) continue;  // nothing after the last beat
            const double t = time_at(k, h.frac);
            switch (h.drum) {
                case Drum::kick: {
                    double g = h.gain;
                    if (spec.downbeat_accent && !is_downbeat[k]) g *= kOffDownbeatKickScale;
                    add_kick(centre, t, g);
                    break;
                }
                case Drum::snare:
                    add_snare(centre, t, h.gain, rng);
                    break;
                case Drum::hat_closed:
                    add_hihat(side, t, h.gain, false, rng);
                    break;
                case Drum::hat_open:
                    add_hihat(side, t, h.gain, true, rng);
                    break;
            }
        }
        if (spec.downbeat_accent && is_downbeat[k] && spec.pattern == DrumPattern::backbeat_heavy) {
            // Even the trap keeps a (quiet) accent on the one, as such songs do.
            add_kick(centre, beats[k], 0.25);
        }

        if (spec.phrase_accent) {
            if (is_eight[k]) add_crash(side, beats[k], kCrashGain, rng);
            // A snare fill in the beat before each 8-count start leads the ear into it.
            if (k + 1 < n && is_eight[k + 1]) {
                for (int q = 0; q < 4; ++q)
                    add_snare(centre, time_at(k, 0.25 * q), 0.35 + 0.15 * q, rng);
            }
        }

        const Chord chord = progression[static_cast<std::size_t>(((bar % 4) + 4) % 4)];
        const double root_hz = midi_to_hz(key_root_midi + chord.offset);
        if (spec.bass) {
            const bool sparse =
                spec.pattern == DrumPattern::backbeat_heavy || spec.pattern == DrumPattern::waltz;
            if (pos == 0) {
                const double g = spec.downbeat_accent ? 1.0 : 0.75;
                add_bass_note(centre, beats[k], (sparse ? 1.9 : kBassNoteBeats) * period, root_hz,
                              kBassGain * g);
            } else if (!sparse) {
                const double f = pos % 2 == 1 ? root_hz * 1.5 : root_hz * 2.0;  // fifth, octave
                add_bass_note(centre, beats[k], kBassNoteBeats * period, f, 0.75 * kBassGain);
            }
        }
        if (spec.chord_pad && pos == 0) {
            // The bar lasts `meter` beats from here (or to the end of the beats).
            const std::size_t end_k = std::min(n - 1, k + static_cast<std::size_t>(spec.meter));
            const double len = end_k > k ? beats[end_k] - beats[k] : spec.meter * period;
            const int third = chord.minor ? 3 : 4;
            for (int iv : {0, third, 7})
                add_pad_note(centre, beats[k], len,
                             midi_to_hz(key_root_midi + 24 + chord.offset + iv), kPadGain,
                             kPadAttackS);
        }
    }
    if (spec.snr_db) add_noise_at_snr(centre, side, *spec.snr_db, rng);

    RenderedMusic out;
    out.samples = mix_down(centre, side, spec.channels);
    MusicTruth& t = out.truth;
    t.name = spec.name;
    t.sample_rate = spec.sample_rate;
    t.channels = spec.channels;
    t.duration_s = static_cast<double>(centre.samples().size()) / spec.sample_rate;
    t.tempo = spec.tempo;
    t.grid = grid;
    t.first_beat_s = grid.beats.front();
    t.spec = spec;
    t.description = std::string(drum_pattern_name(spec.pattern)) + ", " +
                    std::to_string(spec.meter) + "/4, " + tempo_kind_name(spec.tempo.kind) +
                    " tempo";
    return out;
}

const char* beatless_kind_name(BeatlessKind k) {
    switch (k) {
        case BeatlessKind::silence:
            return "silence";
        case BeatlessKind::pink_noise:
            return "pink_noise";
        case BeatlessKind::sustained_chord:
            return "sustained_chord";
    }
    return "?";
}

RenderedMusic render_beatless(BeatlessKind kind, const std::string& name, double duration_s,
                              int sample_rate, int channels, std::uint64_t seed) {
    if (duration_s <= 0.0 || sample_rate < 8000 || channels < 1 || channels > 8)
        throw std::invalid_argument("bad beatless audio parameters");
    Rng rng(seed);
    MonoBuffer centre(sample_rate, duration_s);
    MonoBuffer side(sample_rate, duration_s);
    switch (kind) {
        case BeatlessKind::silence:
            break;
        case BeatlessKind::pink_noise: {
            // Paul Kellet's economy pink filter (three poles): -3 dB/octave over the audio band.
            double b0 = 0, b1 = 0, b2 = 0;
            for (double& v : centre.samples()) {
                const double w = rng.uniform(-1.0, 1.0);
                b0 = 0.99765 * b0 + w * 0.0990460;
                b1 = 0.96300 * b1 + w * 0.2965164;
                b2 = 0.57000 * b2 + w * 1.0526913;
                v = 0.3 * (b0 + b1 + b2 + w * 0.1848);
            }
            break;
        }
        case BeatlessKind::sustained_chord: {
            const int root = 48 + rng.integer(0, 11);
            // A slow two-second swell: no onset anywhere.
            for (int iv : {0, 4, 7, 12})
                add_pad_note(centre, 0.0, duration_s, midi_to_hz(root + iv), 0.3, 2.0);
            break;
        }
    }
    RenderedMusic out;
    out.samples = mix_down(centre, side, channels);
    MusicTruth& t = out.truth;
    t.name = name;
    t.sample_rate = sample_rate;
    t.channels = channels;
    t.duration_s = static_cast<double>(centre.samples().size()) / sample_rate;
    t.grid.tempo.reset();
    t.description = std::string(beatless_kind_name(kind)) + " (no beats)";
    return out;
}

}  // namespace choreoseg::gen

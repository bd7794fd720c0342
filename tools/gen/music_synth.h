// SPDX-License-Identifier: GPL-3.0-or-later
// Synthetic music with exact beat truth: drums, bass and an optional chord pad rendered
// from a beat list. Options cover the cases a beat tracker must survive (tempo ramps and
// steps, 3/4, swing, syncopation, backbeat-heavy "anti-phase" arrangements, leading
// silence, noise) and the cues it should use (downbeat accents, a phrase accent on every
// 8-count start, harmony changing on bar lines).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "gen/tempo_curve.h"

namespace choreoseg::gen {

enum class DrumPattern {
    rock,            // kick 1 & 3, snare 2 & 4, straight eighth hats
    four_on_floor,   // kick every beat, clap 2 & 4, open hats on the off-beats
    syncopated,      // kicks off the beat, ghost snares, sixteenth hats
    backbeat_heavy,  // weak kick on 1, loud snare 2 & 4, loud off-beat hats: the anti-phase trap
    waltz,           // 3/4: kick on 1, snare+hat on 2 and 3
};
const char* drum_pattern_name(DrumPattern p);

struct MusicSpec {
    std::string name = "piece";
    int sample_rate = 44100;
    int channels = 1;
    double duration_s = 24.0;
    TempoCurve tempo = TempoCurve::constant(120.0);
    int meter = 4;
    double first_beat_s = 0.5;  // everything before it is silence
    // Last beat at least this long before the end, so the final hit is heard whole.
    double tail_s = 1.0;
    int pickup_beats = 0;       // beats before the first downbeat (0 .. meter-1)
    int eight_count_phase = 0;  // 0: the first downbeat starts an 8-count; 1: the second does
    DrumPattern pattern = DrumPattern::rock;
    double swing =
        0.5;  // where the off-beat eighth sits within the beat (0.5 straight, 2/3 triplet)
    bool downbeat_accent = true;  // louder kick and a bass root on every downbeat
    bool phrase_accent = true;    // crash + snare fill into every 8-count start
    bool bass = true;
    bool chord_pad = false;        // harmony that changes on bar lines
    std::optional<double> snr_db;  // white noise added at this signal-to-noise ratio
    std::uint64_t seed = 1;
};

// What is in a rendered piece, exactly.
struct MusicTruth {
    std::string name;
    int sample_rate = 44100;
    int channels = 1;
    double duration_s = 0.0;
    // nullopt for beatless audio (silence, noise, a held chord).
    std::optional<TempoCurve> tempo;
    audio::BeatGrid grid;  // tempo.bpm in the grid is the median beat rate
    std::optional<double> first_beat_s;
    std::string description;        // what kind of piece, for humans and corpus indices
    std::optional<MusicSpec> spec;  // the options it was made with (none for beatless)
};

struct RenderedMusic {
    std::vector<float> samples;  // interleaved, channels per frame, peak <= peak_level
    MusicTruth truth;
};

// Renders a piece; deterministic for a given spec (including its seed).
// Throws std::invalid_argument for an impossible spec (meter < 2, pickup >= meter, ...).
RenderedMusic render_music(const MusicSpec& spec);

enum class BeatlessKind { silence, pink_noise, sustained_chord };
const char* beatless_kind_name(BeatlessKind k);
// Audio with no beat at all; its truth has no tempo and an empty grid.
RenderedMusic render_beatless(BeatlessKind kind, const std::string& name, double duration_s,
                              int sample_rate, int channels, std::uint64_t seed);

// The beat grid a spec implies (beats, downbeats, 8-counts), without rendering audio.
audio::BeatGrid grid_for(const MusicSpec& spec);

}  // namespace choreoseg::gen

// SPDX-License-Identifier: GPL-3.0-or-later
// The synthetic dev corpus for beat tracking: varied pieces with exact truth, plus
// beatless ones whose truth is "no beats". Generated at test/tuning time, never committed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gen/music_synth.h"

namespace choreoseg::gen {

// One corpus entry: either a music spec or a beatless kind.
struct CorpusEntry {
    std::string name;
    bool beatless = false;
    MusicSpec spec;                             // when !beatless
    BeatlessKind kind = BeatlessKind::silence;  // when beatless
};

struct CorpusOptions {
    std::uint64_t seed = 1;
    int sample_rate = 44100;
};

// The corpus's pieces (16 with beats, 3 without), their details varied by seed.
std::vector<CorpusEntry> music_corpus_entries(const CorpusOptions& opt);

// Writes NAME.wav, NAME.beats and NAME.json for every entry, and index.json listing them
// ({"seed", "pieces": [{"name","wav","beats","truth","has_beats","description"}]}).
// Creates `dir` if needed. Returns the number of pieces written.
std::size_t write_music_corpus(const std::string& dir, const CorpusOptions& opt);

// Writes one piece's three files into dir (used by the corpus and by tools).
void write_piece(const std::string& dir, const std::string& name, const RenderedMusic& music);

}  // namespace choreoseg::gen

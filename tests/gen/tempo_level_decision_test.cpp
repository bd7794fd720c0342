// SPDX-License-Identifier: GPL-3.0-or-later
// The tempo-level decision (octave, 3:2) on generated music whose tempo is exact: every
// drum pattern at slow, middle and fast tempi must be heard at its own beat, not at twice,
// half or 3:2 of it. Not asserted, both levels a listener may count as well and both listed
// in docs/beat-accuracy.md: a four-on-the-floor at 220 BPM is heard at 110, the syncopated
// pattern (sixteenth hats) below 68 BPM at twice its tempo.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "choreoseg/audio/analyze.h"
#include "gen/music_synth.h"

using namespace choreoseg;

namespace {
struct Case {
    gen::DrumPattern pattern;
    int meter;
    double bpm;
};

double heard_bpm(const Case& c, std::uint64_t seed) {
    gen::MusicSpec s;
    s.name = std::string(gen::drum_pattern_name(c.pattern)) + "@" + std::to_string(c.bpm);
    s.sample_rate = 16000;
    s.duration_s = 24.0;
    s.tempo = gen::TempoCurve::constant(c.bpm);
    s.meter = c.meter;
    s.pattern = c.pattern;
    s.seed = seed;
    const auto m = gen::render_music(s);
    const auto a = audio::analyze_samples(m.samples.data(), m.samples.size(), s.sample_rate);
    return a.grid.tempo ? a.grid.tempo->bpm : 0.0;
}
}  // namespace

TEST(TempoLevelDecision, GeneratedPiecesAreHeardAtTheirOwnBeat) {
    using P = gen::DrumPattern;
    const Case cases[] = {
        {P::rock, 4, 72},           {P::rock, 4, 100},           {P::rock, 4, 128},
        {P::rock, 4, 165},          {P::four_on_floor, 4, 90},   {P::four_on_floor, 4, 124},
        {P::four_on_floor, 4, 150}, {P::syncopated, 4, 84},      {P::syncopated, 4, 112},
        {P::backbeat_heavy, 4, 96}, {P::backbeat_heavy, 4, 132}, {P::waltz, 3, 90},
        {P::waltz, 3, 150},         {P::rock, 4, 60},            {P::rock, 4, 200},
        {P::syncopated, 4, 68},     {P::waltz, 3, 190},
    };
    for (const auto& c : cases) {
        const double bpm = heard_bpm(c, 7);
        EXPECT_NEAR(bpm, c.bpm, 0.04 * c.bpm)
            << gen::drum_pattern_name(c.pattern) << " at " << c.bpm << " BPM heard at " << bpm
            << " (ratio " << bpm / c.bpm << ")";
    }
}

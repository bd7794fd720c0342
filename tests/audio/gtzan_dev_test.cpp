// SPDX-License-Identifier: GPL-3.0-or-later
// Real songs with soft onsets that an onset-periodicity gate once called beatless (shared
// data; skipped when absent). Annotations: gtzan_beats/annotations (see its SOURCES.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "audio/test_signals.h"
#include "choreoseg/audio/analyze.h"
#include "support/test_support.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
struct Annotated {
    std::vector<double> beats;
    double bpm = 0;
};

Annotated annotation(const std::filesystem::path& data, const std::string& clip) {
    const auto dot = clip.find('.');
    const std::string stem = "gtzan_" + clip.substr(0, dot) + "_" + clip.substr(dot + 1);
    Annotated a;
    std::istringstream in(read_file(data / "gtzan_beats/annotations/beats" / (stem + ".beats")));
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) a.beats.push_back(std::stod(line));
    a.bpm = std::stod(read_file(data / "gtzan_beats/annotations/tempo" / (stem + ".bpm")));
    return a;
}
}  // namespace

const std::string kSlowBlues = "blues.00091";

TEST(GtzanDev, SoftOnsetSongsGetTheirBeats) {
    CHOREOSEG_REQUIRE_SHARED_DATA(audio_dir, "gtzan_dev/audio");
    const auto data = *audio_dir_root;
    // A 12-bar blues, a jazz trio and a slow blues: all "no beat" before the flux gate.
    for (const std::string clip : {"blues.00031", "jazz.00054", "blues.00091"}) {
        const auto truth = annotation(data, clip);
        const auto a = audio::analyze_file((audio_dir / (clip + ".ogg")).string());
        ASSERT_TRUE(a.grid.tempo) << clip << ": " << (a.warnings.empty() ? "" : a.warnings[0]);
        if (clip == kSlowBlues) {
            // The tempo-level model hears this slow blues at half the annotated beat (62 for
            // 125 BPM; docs/beat-accuracy.md): its beat is still a level of the annotated one.
            EXPECT_NEAR(a.grid.tempo->bpm, truth.bpm / 2, truth.bpm / 2 * 0.04) << clip;
            ASSERT_GE(a.grid.beats.size(), 25u) << clip;
            continue;
        }
        EXPECT_NEAR(a.grid.tempo->bpm, truth.bpm, truth.bpm * 0.04) << clip;
        ASSERT_GE(a.grid.beats.size(), 40u) << clip;
    }
}

TEST(GtzanDev, SoftOnsetSongsAreOnTheBeat) {
    CHOREOSEG_REQUIRE_SHARED_DATA(audio_dir, "gtzan_dev/audio");
    const auto data = *audio_dir_root;
    for (const std::string clip : {"jazz.00054", "blues.00091"}) {
        const auto truth = annotation(data, clip);
        const auto a = audio::analyze_file((audio_dir / (clip + ".ogg")).string());
        // At half the annotated tempo (kSlowBlues) every heard beat should still be on one.
        const double on_beat = clip == kSlowBlues ? hit_rate(a.grid.beats, truth.beats, 0.07)
                                                  : hit_rate(truth.beats, a.grid.beats, 0.07);
        EXPECT_GE(on_beat, 0.8) << clip;
    }
}

// SPDX-License-Identifier: GPL-3.0-or-later
// The generated sample (tools/gen) written once per test binary: a dance, its song and the
// exact truth, so pipeline tests run on data the project makes itself.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gen/sample.h"
#include "support/test_support.h"

namespace choreoseg::test {

struct GeneratedTake {
    std::string bvh;
    std::string wav;
    gen::SampleOptions options;  // offset_s, first_beat_s, bpm of the sample
    std::vector<double> truth_audio_s;  // boundary times on the song's clock
    std::filesystem::path dir;
};

// Generated on first use with the sample's defaults; lives as long as the test binary.
const GeneratedTake& generated_take();

}  // namespace choreoseg::test

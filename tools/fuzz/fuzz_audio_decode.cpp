// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes audio decoding (libsndfile through its virtual I/O) and the whole beat analysis,
// from the encoded bytes in memory.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "choreoseg/audio/analyze.h"
#include "fuzz_check.h"

namespace au = choreoseg::audio;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name = "fuzz.audio";
    try {
        const au::AudioAnalysis a = au::analyze_encoded(data, size, name);
        const auto& beats = a.grid.beats;
        for (std::size_t i = 0; i < beats.size(); ++i) {
            FUZZ_CHECK(std::isfinite(beats[i]) && beats[i] >= 0.0);
            if (i > 0) FUZZ_CHECK(beats[i] > beats[i - 1]);
        }
        FUZZ_CHECK(std::isfinite(a.info.duration_s) && a.info.duration_s >= 0.0);
        bool grid_valid = true;
        try {
            a.grid.validate();
        } catch (const std::invalid_argument&) {
            grid_valid = false;
        }
        FUZZ_CHECK(grid_valid);
    } catch (const au::DecodeError& e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind(name, 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
    return 0;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes audio decoding and the whole beat analysis. The audio module exposes decoding by
// path only (no memory or libsndfile virtual-I/O entry point), so each input is written to a
// private temporary file first; that costs a few microseconds per run.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "choreoseg/audio/analyze.h"
#include "fuzz_check.h"

namespace au = choreoseg::audio;

namespace {

// /dev/shm keeps the per-input write in memory; falls back to TMPDIR or /tmp.
std::string scratch_path() {
    const char* dir = std::getenv("CHOREOSEG_FUZZ_TMP");
    std::string base = dir ? dir : (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    return base + "/choreoseg-fuzz-audio-" + std::to_string(getpid()) + ".bin";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = scratch_path();
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        if (size) std::fwrite(data, 1, size, f);
        std::fclose(f);
    } else {
        return 0;
    }
    try {
        const au::AudioAnalysis a = au::analyze_file(path);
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
        FUZZ_CHECK(what.rfind(path, 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
    std::remove(path.c_str());
    return 0;
}

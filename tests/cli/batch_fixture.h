// SPDX-License-Identifier: GPL-3.0-or-later
// A small beats-only set the batch end-to-end tests run: click tracks of known tempo, a
// corrupt file and a missing one, listed in a manifest with manual BPMs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch_e2e_support.h"
#include "support/test_support.h"

namespace choreoseg::test {

struct BatchSet {
    std::filesystem::path manifest;
    std::size_t items = 0;
};

// `copies` rows per song (ids song<bpm>_<copy>), each checked against its true BPM, plus
// (when with_bad) one corrupt, one missing file and one wrong manual BPM.
inline BatchSet make_click_set(const std::filesystem::path& dir, std::size_t copies, bool with_bad,
                               double duration_s = 6.0) {
    std::filesystem::create_directories(dir / "songs");
    std::string csv = "id,audio,check_bpm\n";
    std::size_t n = 0;
    for (int bpm : {96, 120, 150}) {
        const std::string song = "songs/click" + std::to_string(bpm) + ".wav";
        write_click_wav(dir / song, bpm, duration_s);
        for (std::size_t c = 0; c < copies; ++c, ++n)
            csv += "song" + std::to_string(bpm) + "_" + std::to_string(c) + "," + song + "," + std::to_string(bpm) + "\n";
    }
    if (with_bad) {
        write_file(dir / "songs" / "corrupt.wav", "RIFF\x10\x00\x00\x00WAVEjunkjunkjunk");
        csv += "corrupt,songs/corrupt.wav,120\n";
        csv += "missing,songs/no-such-song.wav,120\n";
        csv += "wrong_bpm,songs/click120.wav,90\n";
        n += 3;
    }
    write_file(dir / "manifest.csv", csv);
    return {dir / "manifest.csv", n};
}

inline nlohmann::json load_json(const std::filesystem::path& p) { return nlohmann::json::parse(read_file(p)); }

// A summary's rows without the time each took: what two runs of one input must share.
inline nlohmann::json comparable_items(const nlohmann::json& summary) {
    nlohmann::json items = summary.at("items");
    for (auto& item : items) item.erase("seconds");
    return items;
}

}  // namespace choreoseg::test

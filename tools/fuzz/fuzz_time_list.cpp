// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the truth/prediction reader of `choreoseg eval` (every format it sniffs), the BPM
// file reader, and the beat metrics on whatever the reader accepts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "choreoseg/eval/beat_metrics.h"
#include "choreoseg/eval/time_list_reader.h"
#include "fuzz_check.h"

namespace fu = choreoseg::fusion;

namespace {

const std::string kName = "fuzz.txt";

// Errors are one line that starts with the file's name.
void check_message(const fu::TimeListError& e) {
    const std::string what = e.what();
    FUZZ_CHECK(what.rfind(kName, 0) == 0);
    FUZZ_CHECK(what.find('\n') == std::string::npos);
    FUZZ_CHECK(what.size() < 400);
}

void check_increasing(const std::vector<double>& t, double max_time_s) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        FUZZ_CHECK(std::isfinite(t[i]) && t[i] >= 0.0 && t[i] <= max_time_s);
        if (i > 0) FUZZ_CHECK(t[i] > t[i - 1]);
    }
}

void check_list(const fu::TimeList& l, const fu::TimeListOptions& o) {
    check_increasing(l.times, o.max_time_s);
    if (l.downbeats) {
        check_increasing(*l.downbeats, o.max_time_s);
        if (l.format != fu::TimeListFormat::Json)  // positions mark a subset of the times
            for (double d : *l.downbeats)
                FUZZ_CHECK(std::binary_search(l.times.begin(), l.times.end(), d));
    }
    if (l.bpm) FUZZ_CHECK(std::isfinite(*l.bpm) && *l.bpm > 0.0);
    // A list scored against itself is perfect wherever the metrics are defined.
    const fu::BeatScores self = fu::score_beats(l.times, l.times, {.trim_before_s = 0.0});
    if (!l.times.empty()) FUZZ_CHECK(self.f.f_measure == 1.0);
    if (l.times.size() >= 2) FUZZ_CHECK(self.continuity.cmlt == 1.0);
    if (l.downbeats) {
        const auto d = fu::score_downbeats(l.times, *l.downbeats, {.trim_before_s = 0.0});
        FUZZ_CHECK(d.f_measure >= 0.0 && d.f_measure <= 1.0);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (const char* key : {"beats", "boundaries"}) {
        fu::TimeListOptions options;
        options.json_key = key;
        try {
            check_list(fu::parse_time_list(text, kName, options), options);
        } catch (const fu::TimeListError& e) {
            check_message(e);
        }
    }
    try {
        const double bpm = fu::parse_bpm_text(text, kName);
        FUZZ_CHECK(std::isfinite(bpm) && bpm > 0.0);
    } catch (const fu::TimeListError& e) {
        check_message(e);
    }
    return 0;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the beat metrics on arbitrary pairs of increasing beat lists: every score stays
// finite, and those defined as fractions stay within [0, 1].
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "choreoseg/eval/beat_metrics.h"
#include "fuzz_check.h"

namespace fu = choreoseg::fusion;

namespace {

bool fraction(double x) { return x >= 0.0 && x <= 1.0; }

}  // namespace

// Input: byte 0 = trim in tenths of a second; then records of 3 bytes: the low bit of the
// first picks the list (reference or estimate), the next two are the gap to that list's
// previous beat in milliseconds, plus 1 ms so the list strictly increases.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    fu::BeatMetricParams params;
    params.trim_before_s = data[0] / 10.0;
    std::vector<double> lists[2];
    double clock[2] = {0.0, 0.0};
    for (std::size_t i = 1; i + 3 <= size; i += 3) {
        const int which = data[i] & 1;
        const unsigned gap_ms = (static_cast<unsigned>(data[i + 1]) << 8) | data[i + 2];
        clock[which] += (gap_ms + 1) / 1000.0;
        lists[which].push_back(clock[which]);
    }
    const fu::BeatScores s = fu::score_beats(lists[0], lists[1], params);
    FUZZ_CHECK(fraction(s.f.f_measure) && fraction(s.f.precision) && fraction(s.f.recall));
    FUZZ_CHECK(s.f.matched <= std::min(s.reference_count, s.estimated_count));
    FUZZ_CHECK(std::isfinite(s.cemgil.correct_level) && s.cemgil.correct_level >= 0.0);
    FUZZ_CHECK(s.cemgil.best_level >= s.cemgil.correct_level);
    FUZZ_CHECK(std::isfinite(s.p_score) && s.p_score >= 0.0);
    FUZZ_CHECK(fraction(s.continuity.cmlc) && fraction(s.continuity.cmlt));
    FUZZ_CHECK(fraction(s.continuity.amlc) && fraction(s.continuity.amlt));
    FUZZ_CHECK(s.continuity.cmlc <= s.continuity.cmlt && s.continuity.amlc <= s.continuity.amlt);
    FUZZ_CHECK(s.continuity.cmlt <= s.continuity.amlt);
    // log2(bins) minus an entropy that can reach it: rounding may dip a hair below zero.
    FUZZ_CHECK(s.information_gain >= -1e-12 && s.information_gain <= 1.0);
    return 0;
}

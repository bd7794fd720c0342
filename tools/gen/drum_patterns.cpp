// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/drum_patterns.h"

namespace choreoseg::gen {

const char* drum_pattern_name(DrumPattern p) {
    switch (p) {
        case DrumPattern::rock:
            return "rock";
        case DrumPattern::four_on_floor:
            return "four_on_floor";
        case DrumPattern::syncopated:
            return "syncopated";
        case DrumPattern::backbeat_heavy:
            return "backbeat_heavy";
        case DrumPattern::waltz:
            return "waltz";
    }
    return "?";
}

double swung(double frac, double swing) {
    if (frac <= 0.5) return frac / 0.5 * swing;
    return swing + (frac - 0.5) / 0.5 * (1.0 - swing);
}

namespace {
std::vector<DrumHit> four_beat_bar(DrumPattern pattern) {
    std::vector<DrumHit> h;
    switch (pattern) {
        case DrumPattern::rock:
            h = {{0, 0, Drum::kick, 1.0},
                 {2, 0, Drum::kick, 0.85},
                 {1, 0, Drum::snare, 0.8},
                 {3, 0, Drum::snare, 0.8}};
            for (int b = 0; b < 4; ++b) {
                h.push_back({b, 0.0, Drum::hat_closed, 0.35});
                h.push_back({b, 0.5, Drum::hat_closed, 0.25});
            }
            break;
        case DrumPattern::four_on_floor:
            for (int b = 0; b < 4; ++b) {
                h.push_back({b, 0.0, Drum::kick, 0.95});
                h.push_back({b, 0.5, Drum::hat_open, 0.3});
            }
            h.push_back({1, 0, Drum::snare, 0.6});
            h.push_back({3, 0, Drum::snare, 0.6});
            break;
        case DrumPattern::syncopated:
            h = {{0, 0, Drum::kick, 1.0},     {1, 0.5, Drum::kick, 0.7},
                 {2, 0.75, Drum::kick, 0.6},  {1, 0, Drum::snare, 0.8},
                 {3, 0, Drum::snare, 0.8},    {3, 0.75, Drum::snare, 0.2},
                 {2, 0.25, Drum::snare, 0.15}};
            for (int b = 0; b < 4; ++b)
                for (int q = 0; q < 4; ++q)
                    h.push_back({b, q * 0.25, Drum::hat_closed, q == 0 ? 0.3 : 0.18});
            break;
        case DrumPattern::backbeat_heavy:
            // Everything loud sits between the downbeats: a tracker that follows energy
            // alone locks half a beat (or a beat) out of phase.
            h = {{0, 0, Drum::kick, 0.5}, {1, 0, Drum::snare, 1.0}, {3, 0, Drum::snare, 1.0}};
            for (int b = 0; b < 4; ++b) h.push_back({b, 0.5, Drum::hat_open, 0.6});
            break;
        case DrumPattern::waltz:
            h = {{0, 0, Drum::kick, 1.0},
                 {1, 0, Drum::snare, 0.45},
                 {2, 0, Drum::snare, 0.45},
                 {3, 0, Drum::snare, 0.45}};
            for (int b = 0; b < 4; ++b) h.push_back({b, 0.0, Drum::hat_closed, 0.25});
            break;
    }
    return h;
}
}  // namespace

std::vector<DrumHit> bar_hits(DrumPattern pattern, int meter) {
    std::vector<DrumHit> out;
    for (const DrumHit& hit : four_beat_bar(pattern)) {
        if (hit.beat_in_bar < meter) out.push_back(hit);
    }
    // Longer bars repeat the last two beats of the four-beat bar.
    for (int b = 4; b < meter; ++b) {
        for (const DrumHit& hit : four_beat_bar(pattern)) {
            if (hit.beat_in_bar == 2 + (b % 2)) out.push_back({b, hit.frac, hit.drum, hit.gain});
        }
    }
    return out;
}

}  // namespace choreoseg::gen

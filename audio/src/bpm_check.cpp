// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/audio/bpm_check.h"

#include <cmath>
#include <utility>

namespace choreoseg::audio {

const char* to_string(BpmRelation r) {
    switch (r) {
        case BpmRelation::Same:
            return "same";
        case BpmRelation::Double:
            return "double";
        case BpmRelation::Half:
            return "half";
        case BpmRelation::ThreeHalves:
            return "three_halves";
        case BpmRelation::TwoThirds:
            return "two_thirds";
        case BpmRelation::Other:
            return "other";
    }
    return "other";
}

BpmCheck check_bpm(double manual_bpm, double estimated_bpm, double tolerance_pct,
                   const std::vector<TempoLevel>& levels, double min_level_probability) {
    BpmCheck c;
    c.manual_bpm = manual_bpm;
    c.estimated_bpm = estimated_bpm > 0 ? estimated_bpm : 0;
    if (!(manual_bpm > 0) || !(estimated_bpm > 0)) return c;
    c.ratio = estimated_bpm / manual_bpm;
    const double tol = tolerance_pct / 100.0;
    static const std::pair<double, BpmRelation> kRelations[] = {
        {1.0, BpmRelation::Same},
        {2.0, BpmRelation::Double},
        {0.5, BpmRelation::Half},
        {1.5, BpmRelation::ThreeHalves},
        {2.0 / 3.0, BpmRelation::TwoThirds}};
    for (const auto& [r, rel] : kRelations) {
        if (std::abs(c.ratio / r - 1.0) <= tol) {
            c.relation = rel;
            break;
        }
    }
    if (c.relation != BpmRelation::Same) {
        for (const auto& l : levels) {
            if (l.probability >= min_level_probability && l.bpm > 0 &&
                std::abs(l.bpm / manual_bpm - 1.0) <= tol) {
                c.estimated_bpm = l.bpm;
                c.ratio = l.bpm / manual_bpm;
                c.relation = BpmRelation::Same;
                break;
            }
        }
    }
    c.agrees = c.relation == BpmRelation::Same;
    return c;
}

}  // namespace choreoseg::audio

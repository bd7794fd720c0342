// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary.h"

namespace choreoseg::fusion {

const char* source_name(BoundarySource s) {
    switch (s) {
        case BoundarySource::EightCount: return "eight_count";
        case BoundarySource::Symmetry: return "symmetry";
        case BoundarySource::Footstep: return "footstep";
        case BoundarySource::FourBeats: return "four_beats";
        case BoundarySource::MotionBeat: return "motion_beat";
        case BoundarySource::Repetition: return "repetition";
        case BoundarySource::BarLine: return "bar_line";
    }
    return "unknown";
}

}  // namespace choreoseg::fusion

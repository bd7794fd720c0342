// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/segment_params.h"

namespace choreoseg::fusion {

SegmentParams paper_params(SegmentParams p) {
    p.min_segment_beats = 0.0;
    p.merge_window_beats = 0.0;
    p.downbeat_window_beats = 0.0;
    p.drop_unsnapped_footsteps = false;
    p.min_cues = 1;
    p.off_bar_min_cues = 1;
    p.repetition_threshold = 2.0;  // off: the paper has no repetition cue
    p.repetition_gates_cues = false;
    p.learned_decision = false;  // the paper decides by its rules
    return p;
}

}  // namespace choreoseg::fusion

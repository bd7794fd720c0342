// SPDX-License-Identifier: GPL-3.0-or-later
// shiratori: weight-effort minima (motion beats) snapped to beats (Shiratori et al. 2004).
#include "method_runs.h"
#include "method_steps.h"

namespace choreoseg::fusion {

std::vector<Candidate> run_shiratori(const MethodInput& in, Segmentation&) {
    return merge_candidates(snap_candidates(in.grid, event_audio_times(in.candidates.motion_beats, in.timeline),
                                            BoundarySource::MotionBeat, in.params.snap_window_beats,
                                            Unsnapped::Drop));
}

}  // namespace choreoseg::fusion

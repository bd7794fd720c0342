// SPDX-License-Identifier: GPL-3.0-or-later
// symmetry: the arms' symmetry switches alone, snapped to beats (unsnappable ones dropped).
#include "method_runs.h"
#include "method_steps.h"

namespace choreoseg::fusion {

std::vector<Candidate> run_symmetry(const MethodInput& in, Segmentation&) {
    return merge_candidates(snap_candidates(in.grid, event_audio_times(in.candidates.symmetry, in.timeline),
                                            BoundarySource::Symmetry, in.params.snap_window_beats, Unsnapped::Drop));
}

}  // namespace choreoseg::fusion

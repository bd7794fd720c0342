// SPDX-License-Identifier: GPL-3.0-or-later
// footsteps: the footstep candidates alone, snapped, with the footstep-interval rule.
#include "method_runs.h"
#include "method_steps.h"

namespace choreoseg::fusion {

std::vector<Candidate> run_footsteps(const MethodInput& in, Segmentation&) {
    auto c = refined_footsteps(in.grid, in.candidates, in.timeline, in.params);
    const auto footsteps = c;
    apply_footstep_interval_rule(c, in.grid, footsteps, in.params);
    return c;
}

}  // namespace choreoseg::fusion

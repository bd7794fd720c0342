// SPDX-License-Identifier: GPL-3.0-or-later
// beats8: a boundary on every 8-count start, from the grid alone.
#include "method_runs.h"
#include "method_steps.h"

namespace choreoseg::fusion {

std::vector<Candidate> run_beats8(const MethodInput& in, Segmentation&) { return eight_count_candidates(in.grid); }

}  // namespace choreoseg::fusion

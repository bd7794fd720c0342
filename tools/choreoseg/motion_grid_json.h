// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid heard from the dancer, as `choreoseg beats --mocap` prints it: the beats JSON
// contract with "mocap" in place of "audio" (and `segment` embeds it as "grid").
#pragma once

#include <nlohmann/json.hpp>

#include "choreoseg/motion/motion_beat_grid.h"
#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::cli {

// {"mocap": {path, format, frames, fps, danced_s: [from, to]}, "tempo": {"bpm", "confidence"}
//  | null, "meter", "meter_confidence", "beats", "downbeats", "eight_counts", "tracker":
//  "motion", "no_beat_reason" (only without a tempo)}; times on the mocap clock, seconds
// rounded to 0.1 ms as the audio grid's. `shift_s` is added to every time (the audio time of
// mocap frame 0, when the grid is laid on the music's clock).
nlohmann::json motion_grid_to_json(const motion::MotionGrid& grid, const pipeline::TakeDescription& mocap, double shift_s = 0.0);

}  // namespace choreoseg::cli

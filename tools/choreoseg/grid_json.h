// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid as the `beats` command prints it (and `segment` embeds it as "grid"), from
// whichever source the pipeline made it (pipeline/grid_for.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/audio/bpm_check.h"
#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::cli {

// {"audio": {...}, "tempo": {"bpm", "confidence"} | null, "meter", "beats", "downbeats",
//  "eight_counts", "tracker"}; times in seconds rounded to 0.1 ms. A heard grid, or one read
// from a beats file ("audio" and "tracker" only when the file gave them).
nlohmann::json heard_grid_json(const pipeline::MusicGrid& grid);

// The beats JSON of a grid built by hand (--bpm): same shape as `choreoseg beats` writes.
nlohmann::json manual_grid_json(const audio::BeatGrid& grid);

// Any grid the pipeline made, in its own shape: heard_grid_json, manual_grid_json, or
// motion_grid_to_json (the take it was seen in, every time shifted by shift_s).
nlohmann::json music_grid_json(const pipeline::MusicGrid& grid, const pipeline::TakeDescription& take = {},
                               double shift_s = 0.0);

// {"manual_bpm", "estimated_bpm" (null when no tempo), "ratio", "relation", "agrees"}.
nlohmann::json bpm_check_to_json(const audio::BpmCheck& check);

// One line per beat: "time<TAB>position_in_bar" (1 = downbeat), as GTZAN/Ballroom annotate.
std::string grid_to_beats_text(const audio::BeatGrid& grid);

// Audacity point labels "start<TAB>end<TAB>count", count 1..2*meter within each 8-count.
std::string grid_to_labels_text(const audio::BeatGrid& grid);

}  // namespace choreoseg::cli

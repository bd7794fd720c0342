// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid as the `beats` command prints it (and `segment` embeds it as "grid").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/audio/bpm_check.h"

namespace choreoseg::cli {

// {"audio": {...}, "tempo": {"bpm", "confidence"} | null, "meter", "beats", "downbeats",
//  "eight_counts", "tracker"}; times in seconds rounded to 0.1 ms.
nlohmann::json grid_to_json(const audio::AudioAnalysis& analysis, const char* tracker_name);

// {"manual_bpm", "estimated_bpm" (null when no tempo), "ratio", "relation", "agrees"}.
nlohmann::json bpm_check_to_json(const audio::BpmCheck& check);

// One line per beat: "time<TAB>position_in_bar" (1 = downbeat), as GTZAN/Ballroom annotate.
std::string grid_to_beats_text(const audio::BeatGrid& grid);

// Audacity point labels "start<TAB>end<TAB>count", count 1..2*meter within each 8-count.
std::string grid_to_labels_text(const audio::BeatGrid& grid);

}  // namespace choreoseg::cli

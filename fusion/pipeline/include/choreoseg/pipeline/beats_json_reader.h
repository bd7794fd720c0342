// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a beats JSON back (the shape `choreoseg beats` writes, and the "grid" a segment
// JSON embeds): the beats, their bars and 8-counts, the tempo and, when recorded, the song.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/core/beat_grid.h"

namespace choreoseg::pipeline {

// nullopt unless `grid_json` is an object with increasing "beats"; downbeats and 8-counts
// are matched to the beats within a millisecond.
std::optional<audio::BeatGrid> grid_from_json(const nlohmann::json& grid_json);

// The "audio" object of a beats JSON (path, sample_rate, channels, duration_s), or nullopt
// when it has none.
std::optional<audio::AudioInfo> audio_info_from_json(const nlohmann::json& grid_json);

}  // namespace choreoseg::pipeline

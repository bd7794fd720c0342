// SPDX-License-Identifier: GPL-3.0-or-later
// audio::AnalysisOptions at the command line: the table declaring the beat tracker's tempo
// range and tunables once (flag, JSON key, unit, range, reason; the default is the struct's),
// and what is read from it. `beats`, `segment`, `report`, `plot` and `batch` take these flags.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "choreoseg/audio/analyze.h"
#include "param_table.h"

namespace choreoseg::cli {

const ParamTable<audio::AnalysisOptions>& tracker_param_table();

// --min-bpm, --novelty-smooth-s, ...; help shows each default.
void add_tracker_param_options(CLI::App* cmd, audio::AnalysisOptions& options);

// {"min_bpm": 50, "novelty_smooth_s": 0.02, ...}: every row under its key.
nlohmann::json tracker_params_json(const audio::AnalysisOptions& options);

}  // namespace choreoseg::cli

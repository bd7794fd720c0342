// SPDX-License-Identifier: GPL-3.0-or-later
// fusion::SegmentParams at the command line: one flag per tunable, and the same names in
// the "parameters" object of the segment JSON. Adding a tunable means adding it here once.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "choreoseg/fusion/segment_params.h"

namespace choreoseg::cli {

// Flags spelled like the fields (--snap-window-beats); help shows each default.
void add_segment_param_options(CLI::App* cmd, fusion::SegmentParams& params);

// {"snap_window_beats": 0.25, ...}: every field, under its own name.
nlohmann::json segment_params_json(const fusion::SegmentParams& params);

}  // namespace choreoseg::cli

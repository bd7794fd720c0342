// SPDX-License-Identifier: GPL-3.0-or-later
// fusion::SegmentParams at the command line: the table declaring each tunable once (flag,
// JSON key, unit, range, reason; the default is the struct's), and what is read from it.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "choreoseg/fusion/method.h"
#include "choreoseg/fusion/segment_params.h"
#include "param_table.h"

namespace choreoseg::cli {

// Which methods read a row (ParamRow::reader): one fusion::MethodInfo flag each.
enum SegmentParamReader : int {
    kEveryMethod = 0,
    kSnappingMethods,      // MethodInfo::snaps
    kFootstepRuleMethods,  // MethodInfo::footstep_rule
    kOkadaAdditions,       // MethodInfo::okada_additions
};

const ParamTable<fusion::SegmentParams>& segment_param_table();

// Whether `method` reads the rows of `reader`.
bool method_reads(const fusion::MethodInfo& method, SegmentParamReader reader);

// Flags spelled like the fields (--snap-window-beats); help shows each default.
void add_segment_param_options(CLI::App* cmd, fusion::SegmentParams& params);

// {"snap_window_beats": 0.25, ...}: every row under its key, min_confidence as the threshold
// in force, and the boundary model's name.
nlohmann::json segment_params_json(const fusion::SegmentParams& params);

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
// motion::DetectorParams at the command line: the table declaring each detector tunable once
// (flag, JSON key, unit, range, reason; the default is the struct's), and what is read from it.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "choreoseg/motion/detectors.h"
#include "param_table.h"

namespace choreoseg::cli {

const ParamTable<motion::DetectorParams>& detector_param_table();

// --symmetry-threshold-deg, --contact-speed-hps, ...; help shows each default.
void add_detector_param_options(CLI::App* cmd, motion::DetectorParams& params);

// {"theta_dif_threshold_deg": 20, ...}: every row under its key.
nlohmann::json detector_params_json(const motion::DetectorParams& params);

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
// pipeline::SegmentRequest at the command line: the options `segment`, `report` and `plot`
// share (grid, clocks, mocap reading, method and every tunable), so they accept exactly the
// same spellings. The mocap positional and the output options stay with each command.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "choreoseg/pipeline/segment_request.h"

namespace choreoseg::cli {

struct SegmentFlags {
    pipeline::SegmentRequest request;  // the fields a flag sets directly
    std::string method = "okada";
    std::string tracker = "choreoseg";
    std::string grid_from;  // "", "audio" or "motion"
    double offset_s = 0.0;
    bool offset_set = false;
    // Prefixes each warning written to stderr ("choreoseg segment: ...").
    std::string warning_prefix = "choreoseg segment";

    // The request, with the named choices resolved and warnings going to stderr as they arise.
    pipeline::SegmentRequest to_request() const;
};

void add_segment_request_options(CLI::App* cmd, SegmentFlags& flags);

// The --method values, from fusion::all_methods() (`segment`, `report`, `plot`, `batch`).
std::vector<std::string> method_choices();

}  // namespace choreoseg::cli

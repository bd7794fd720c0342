// SPDX-License-Identifier: GPL-3.0-or-later
// What `report` and `plot` both read from the command line, and how they turn it into a
// ReportData: segment the take (the same pipeline and flags as `segment`) or read its JSON,
// draw the mocap's figure and feature lanes, the soundtrack, and score the truth.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/report_data.h"
#include "segment_request_cli.h"

namespace choreoseg::report {

struct ReportInputs {
    // The take, its soundtrack and how to segment them: the same options `segment` takes.
    cli::SegmentFlags segment;
    std::string segments_file;  // a segment JSON written earlier; empty: segment now
    std::string truth;
    double tolerance_beats = 0.5;  // the evaluation tolerance (docs/segmentation-accuracy.md)
    std::string title;
    std::string output;
    const std::string& mocap() const { return segment.request.mocap.path; }
    const std::string& audio() const { return segment.request.audio; }
};

// Registers the shared options on `cmd` (report or plot).
void add_report_input_options(CLI::App* cmd, ReportInputs& in);

// Everything but the audio source (the caller decides between a path and --embed-audio).
ReportData gather_report_data(const ReportInputs& in);

}  // namespace choreoseg::report

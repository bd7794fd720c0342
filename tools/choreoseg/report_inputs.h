// SPDX-License-Identifier: GPL-3.0-or-later
// What `report` and `plot` both read from the command line, and how they turn it into a
// ReportData: run `segment` (in-process, with the same segment flags) or read its JSON,
// load the mocap for the figure and the feature lanes, hear the soundtrack, score the truth.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/report_data.h"

namespace choreoseg::report {

struct ReportInputs {
    std::string mocap;
    std::string audio;
    std::string segments_file;  // a segment JSON written earlier; empty: run segment now
    std::string truth;
    double tolerance_beats = 0.5;  // issue 5's evaluation tolerance
    std::string title;
    std::string output;
    // Mocap loading, used by the report and passed on to segment.
    std::string mocap_format = "auto";
    std::optional<double> fps;
    std::vector<std::string> joints;
    std::string body_profile;
    // Segment options passed on as given (segment checks them).
    std::map<std::string, std::string> segment_values;
    std::map<std::string, bool> segment_flags;
};

// Registers the shared options on `cmd` (report or plot).
void add_report_input_options(CLI::App* cmd, ReportInputs& in);

// The arguments `choreoseg segment` gets for these inputs (without the program name).
std::vector<std::string> segment_arguments(const ReportInputs& in);

// Everything but the audio source (the caller decides between a path and --embed-audio).
ReportData gather_report_data(const ReportInputs& in);

}  // namespace choreoseg::report

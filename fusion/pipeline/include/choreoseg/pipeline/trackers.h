// SPDX-License-Identifier: GPL-3.0-or-later
// The table of beat trackers: one entry per audio::Tracker. Their command-line names, the
// "tracker" a heard grid records and the allowed values of --tracker all come from it, so a
// new tracker is its audio code plus one line in trackers.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "choreoseg/audio/analyze.h"

namespace choreoseg::pipeline {

struct TrackerEntry {
    audio::Tracker tracker;
    std::string name;         // --tracker value and the grid's "tracker": "choreoseg"
    std::string description;  // for help: "learned activation"; the first is the default
    // Whether `segment`, `report`, `plot` and `batch` offer it. The learned activation is
    // offered by `beats` alone until its segmentation accuracy is measured.
    bool segments = true;
};

// Every tracker, the default first.
const std::vector<TrackerEntry>& trackers();

const std::string& tracker_name(audio::Tracker tracker);
std::optional<audio::Tracker> parse_tracker(std::string_view name);

// The --tracker values a command accepts: every tracker's name, or only those that segment.
std::vector<std::string> tracker_choices(bool segmenting);

// "choreoseg (default), net (learned activation) or aubio (reference)": every tracker.
std::string tracker_help();

}  // namespace choreoseg::pipeline

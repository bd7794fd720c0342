// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/trackers.h"

#include <stdexcept>

namespace choreoseg::pipeline {

const std::vector<TrackerEntry>& trackers() {
    static const std::vector<TrackerEntry> table = {
        {audio::Tracker::Choreoseg, "choreoseg", "default", true},
        {audio::Tracker::Net, "net", "learned activation", false},
        {audio::Tracker::Aubio, "aubio", "reference", true},
    };
    return table;
}

const std::string& tracker_name(audio::Tracker tracker) {
    for (const auto& t : trackers())
        if (t.tracker == tracker) return t.name;
    throw std::logic_error("a tracker missing from the tracker table");
}

std::optional<audio::Tracker> parse_tracker(std::string_view name) {
    for (const auto& t : trackers())
        if (t.name == name) return t.tracker;
    return std::nullopt;
}

std::vector<std::string> tracker_choices(bool segmenting) {
    std::vector<std::string> out;
    for (const auto& t : trackers())
        if (t.segments || !segmenting) out.push_back(t.name);
    return out;
}

}  // namespace choreoseg::pipeline

namespace choreoseg::pipeline {

std::string tracker_help() {
    const auto& all = trackers();
    std::string out;
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (i > 0) out += i + 1 == all.size() ? " or " : ", ";
        out += all[i].name + " (" + all[i].description + ")";
    }
    return out;
}

}  // namespace choreoseg::pipeline

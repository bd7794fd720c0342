// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>

#include "choreoseg/pipeline/trackers.h"

namespace choreoseg::pipeline {
namespace {

TEST(Trackers, EveryTrackerIsInTheTableOnceAndItsNameParsesBack) {
    for (auto t : {audio::Tracker::Choreoseg, audio::Tracker::Aubio, audio::Tracker::Net}) {
        EXPECT_EQ(std::count_if(trackers().begin(), trackers().end(), [t](const auto& e) { return e.tracker == t; }), 1);
        EXPECT_EQ(parse_tracker(tracker_name(t)), t);
    }
    EXPECT_FALSE(parse_tracker("madmom"));
}

TEST(Trackers, ChoicesAndHelpComeFromTheTable) {
    EXPECT_EQ(tracker_choices(false), (std::vector<std::string>{"choreoseg", "net", "aubio"}));
    EXPECT_EQ(tracker_choices(true), (std::vector<std::string>{"choreoseg", "aubio"}));
    EXPECT_EQ(tracker_help(), "choreoseg (default), net (learned activation) or aubio (reference)");
}

}  // namespace
}  // namespace choreoseg::pipeline

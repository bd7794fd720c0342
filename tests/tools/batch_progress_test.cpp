// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <sstream>

#include "choreoseg/batch_progress.h"

using namespace choreoseg::cli::batch;

namespace {
std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}
BatchItem item(const std::string& id) {
    BatchItem i;
    i.id = id;
    return i;
}
ItemResult result(ItemStatus s, const std::string& error = "") {
    ItemResult r;
    r.status = s;
    r.error = error;
    return r;
}
}  // namespace

TEST(BatchProgress, EtaExtrapolatesThePaceSoFar) {
    EXPECT_FALSE(eta_seconds(0, 10, 5.0).has_value());
    EXPECT_DOUBLE_EQ(*eta_seconds(2, 10, 4.0), 16.0);
    EXPECT_DOUBLE_EQ(*eta_seconds(10, 10, 4.0), 0.0);
}

TEST(BatchProgress, DurationsReadLikeAClock) {
    EXPECT_EQ(format_duration(std::nullopt), "?");
    EXPECT_EQ(format_duration(0.4), "0:00");
    EXPECT_EQ(format_duration(65.0), "1:05");
    EXPECT_EQ(format_duration(43209.0), "12:00:09");
}

TEST(BatchProgress, BarShowsDoneTotalFailuresAndEta) {
    EXPECT_EQ(format_bar(5, 10, 1, 31.0, 10), "[#####.....] 5/10  1 failed  ETA 0:31");
    EXPECT_EQ(format_bar(0, 0, 0, std::nullopt, 4), "[####] 0/0  0 failed  ETA ?");
    EXPECT_EQ(format_line(45, 200, 2, 31.0), "choreoseg batch: 45/200 done, 2 failed, ETA 0:31");
}

TEST(BatchProgress, PlainLinesComeAtTheIntervalNotPerItem) {
    std::ostringstream err;
    double now = 0.0;
    ProgressReporter p(ProgressStyle::Lines, err, 4, [&] { return now; }, 10.0);
    now = 1.0;
    p.item_done(item("a"), result(ItemStatus::Ok));
    now = 2.0;
    p.item_done(item("b"), result(ItemStatus::Ok));
    EXPECT_EQ(err.str(), "") << "too soon for a line";
    now = 11.0;
    p.tick();
    EXPECT_EQ(err.str(), "choreoseg batch: 2/4 done, 0 failed, ETA 0:11\n");
    now = 12.0;
    p.item_done(item("c"), result(ItemStatus::Failed, "c.wav: corrupt"));
    p.item_done(item("d"), result(ItemStatus::Ok));
    p.finish();
    EXPECT_EQ(err.str(),
              "choreoseg batch: 2/4 done, 0 failed, ETA 0:11\n"
              "choreoseg batch: c: failed: c.wav: corrupt\n"
              "choreoseg batch: 4/4 done, 1 failed, took 0:12\n");
    EXPECT_EQ(count(err.str(), "\r"), 0u) << "no carriage returns in a log";
}

TEST(BatchProgress, BarRedrawsInPlaceAndClearsBeforeMessages) {
    std::ostringstream err;
    double now = 0.0;
    ProgressReporter p(ProgressStyle::Bar, err, 2, [&] { return now; });
    now = 1.0;
    p.item_done(item("a"), result(ItemStatus::Ok));
    EXPECT_EQ(err.str().rfind("\r\033[K[", 0), 0u);
    now = 2.0;
    p.item_done(item("b"), result(ItemStatus::Failed, "boom"));
    p.finish();
    const std::string out = err.str();
    EXPECT_NE(out.find("\r\033[Kchoreoseg batch: b: failed: boom\n"), std::string::npos) << out;
    EXPECT_NE(out.find("2/2  1 failed"), std::string::npos) << out;
    EXPECT_EQ(out.back(), '\n') << "the shell prompt must not land on the bar";
}

TEST(BatchProgress, ResumedItemsCountAsDoneButNotInThePace) {
    std::ostringstream err;
    double now = 0.0;
    ProgressReporter p(ProgressStyle::Lines, err, 10, [&] { return now; }, 1.0);
    p.add_done(8);
    now = 4.0;
    p.item_done(item("i"), result(ItemStatus::Ok));
    EXPECT_EQ(err.str(), "choreoseg batch: 9/10 done, 0 failed, ETA 0:04\n");
}

TEST(BatchProgress, QuietPrintsOnlyFailures) {
    std::ostringstream err;
    ProgressReporter p(ProgressStyle::Quiet, err, 2);
    ItemResult warned = result(ItemStatus::Ok);
    warned.warnings = {"the audio ends before the take"};
    p.item_done(item("b"), warned);
    p.item_done(item("a"), result(ItemStatus::Failed, "x"));
    p.message("hello");
    p.finish();
    EXPECT_EQ(err.str(), "choreoseg batch: a: failed: x\n");
}

TEST(BatchProgress, WarningsGetTheirOwnLineAboveTheBar) {
    std::ostringstream err;
    double now = 0.0;
    ProgressReporter p(ProgressStyle::Bar, err, 2, [&] { return now; });
    now = 1.0;
    p.item_done(item("a"), result(ItemStatus::Ok));
    now = 1.01;  // within the redraw interval: the bar is still on screen
    ItemResult warned = result(ItemStatus::Ok);
    warned.warnings = {"song.wav: the audio ends early"};
    p.item_done(item("take1"), warned);
    p.finish();
    const std::string out = err.str();
    // The bar is cleared, the warning starts at the line's beginning, the bar comes back below.
    EXPECT_NE(out.find("\r\033[Kchoreoseg batch: take1: warning: song.wav: the audio ends early\n\r\033[K["),
              std::string::npos)
        << out;
    EXPECT_EQ(out.find("ETA 0:01choreoseg"), std::string::npos) << out;
    const std::string last = out.substr(out.rfind("\r\033[K"));
    EXPECT_NE(last.find("took 0:01"), std::string::npos) << last;
    EXPECT_EQ(last.find("ETA"), std::string::npos) << last;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Progress on stderr: a redrawn bar on a terminal, plain periodic lines otherwise (so CI
// logs stay readable). Each warning and failure is listed on its own line above the bar;
// --quiet leaves only the failures. The last line says how long the run took.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

enum class ProgressStyle { Bar, Lines, Quiet };

// Bar on a terminal, lines otherwise.
ProgressStyle default_progress_style(int fd);

// Remaining time from the pace so far; nullopt before the first item finishes.
std::optional<double> eta_seconds(std::size_t done, std::size_t total, double elapsed_s);

// "1:05", "12:00:09"; "?" for nullopt.
std::string format_duration(std::optional<double> seconds);

// "[#########...........]  45/200  2 failed  ETA 0:31", `width` characters of bar.
std::string format_bar(std::size_t done, std::size_t total, std::size_t failed, std::optional<double> eta_s,
                       std::size_t width);

// "batch: 45/200 done, 2 failed, ETA 0:31".
std::string format_line(std::size_t done, std::size_t total, std::size_t failed, std::optional<double> eta_s);

class ProgressReporter {
public:
    using Clock = std::function<double()>;  // seconds, monotonic

    // A plain line at most every `line_interval_s`; chosen so a long batch logs a few
    // lines a minute without flooding the log.
    static constexpr double kDefaultLineIntervalS = 10.0;
    // A terminal bar redrawn at most this often, so redraws cost nothing measurable.
    static constexpr double kBarRedrawIntervalS = 0.1;
    static constexpr std::size_t kBarWidthChars = 30;

    ProgressReporter(ProgressStyle style, std::ostream& err, std::size_t total, Clock clock = {},
                     double line_interval_s = kDefaultLineIntervalS);

    // Items settled before the pool starts (recalled by --resume).
    void add_done(std::size_t n);
    void item_done(const BatchItem& item, const ItemResult& result);
    void tick();
    void message(const std::string& line);  // one line, above the bar; not with --quiet
    void error(const std::string& line);    // the same, even with --quiet
    void finish();

private:
    void draw(bool force);
    void clear_bar();

    ProgressStyle style_;
    std::ostream& err_;
    std::size_t total_;
    Clock clock_;
    double line_interval_s_;
    double start_s_;
    double last_draw_s_;
    std::size_t done_ = 0;
    std::size_t done_before_start_ = 0;
    std::size_t failed_ = 0;
    bool bar_visible_ = false;
    bool finished_ = false;
};

}  // namespace choreoseg::cli::batch

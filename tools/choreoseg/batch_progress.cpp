// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace choreoseg::cli::batch {

namespace {
double steady_now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressStyle default_progress_style(int fd) { return ::isatty(fd) ? ProgressStyle::Bar : ProgressStyle::Lines; }

std::optional<double> eta_seconds(std::size_t done, std::size_t total, double elapsed_s) {
    if (done == 0 || total < done) return std::nullopt;
    return elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
}

std::string format_duration(std::optional<double> seconds) {
    if (!seconds || !std::isfinite(*seconds) || *seconds < 0) return "?";
    const long s = std::lround(*seconds);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}

std::string format_bar(std::size_t done, std::size_t total, std::size_t failed, std::optional<double> eta_s,
                       std::size_t width) {
    const std::size_t filled = total == 0 ? width : std::min(width, done * width / total);
    // Built by append: GCC 12 warns falsely (-Wrestrict) on chained operator+ here.
    std::string bar;
    bar.reserve(width + 48);
    bar.push_back('[');
    bar.append(filled, '#');
    bar.append(width - filled, '.');
    bar.append("] ");
    bar.append(std::to_string(done));
    bar.push_back('/');
    bar.append(std::to_string(total));
    bar.append("  ");
    bar.append(std::to_string(failed));
    bar.append(" failed  ETA ");
    bar.append(format_duration(eta_s));
    return bar;
}

std::string format_line(std::size_t done, std::size_t total, std::size_t failed, std::optional<double> eta_s) {
    return "choreoseg batch: " + std::to_string(done) + "/" + std::to_string(total) + " done, " + std::to_string(failed) +
           " failed, ETA " + format_duration(eta_s);
}

ProgressReporter::ProgressReporter(ProgressStyle style, std::ostream& err, std::size_t total, Clock clock,
                                   double line_interval_s)
    : style_(style),
      err_(err),
      total_(total),
      clock_(clock ? std::move(clock) : Clock(steady_now_s)),
      line_interval_s_(line_interval_s),
      start_s_(clock_()),
      last_draw_s_(start_s_) {}

void ProgressReporter::add_done(std::size_t n) {
    done_ += n;
    done_before_start_ += n;
}

void ProgressReporter::item_done(const BatchItem& item, const ItemResult& result) {
    ++done_;
    for (const auto& w : result.warnings) message(item.id + ": warning: " + w);
    if (result.status == ItemStatus::Failed) {
        ++failed_;
        error(item.id + ": failed: " + result.error);
    }
    draw(false);
}

void ProgressReporter::tick() { draw(false); }

void ProgressReporter::message(const std::string& line) {
    if (style_ == ProgressStyle::Quiet) return;
    error(line);
}

void ProgressReporter::error(const std::string& line) {
    // On its own line above the bar; the bar is drawn again below it.
    const bool redraw = bar_visible_;
    clear_bar();
    err_ << "choreoseg batch: " << line << "\n" << std::flush;
    if (redraw) draw(true);
}

void ProgressReporter::finish() {
    if (style_ == ProgressStyle::Quiet) return;
    finished_ = true;
    draw(true);
    if (bar_visible_) err_ << "\n" << std::flush;
    bar_visible_ = false;
}

void ProgressReporter::clear_bar() {
    if (!bar_visible_) return;
    err_ << "\r\033[K";
    bar_visible_ = false;
}

void ProgressReporter::draw(bool force) {
    if (style_ == ProgressStyle::Quiet) return;
    const double now = clock_();
    const double interval = style_ == ProgressStyle::Bar ? kBarRedrawIntervalS : line_interval_s_;
    if (!force && now - last_draw_s_ < interval) return;
    last_draw_s_ = now;
    // Pace from the items run in this process; recalled ones took no time.
    const auto eta = eta_seconds(done_ - done_before_start_, total_ - done_before_start_, now - start_s_);
    // The last line says how long the run took; an ETA of nothing left says nothing.
    std::string line = style_ == ProgressStyle::Bar ? format_bar(done_, total_, failed_, eta, kBarWidthChars)
                                                     : format_line(done_, total_, failed_, eta);
    if (finished_) {
        const std::size_t at = line.rfind("ETA ");
        if (at != std::string::npos) line = line.substr(0, at) + "took " + format_duration(now - start_s_);
    }
    if (style_ == ProgressStyle::Bar) {
        err_ << "\r\033[K" << line << std::flush;
        bar_visible_ = true;
    } else {
        err_ << line << "\n" << std::flush;
    }
}

}  // namespace choreoseg::cli::batch

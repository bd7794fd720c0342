// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/refiner.h"

#include <algorithm>
#include <cmath>

#include "choreoseg/fusion/segmentation.h"

namespace choreoseg::fusion {

bool has_source(const Candidate& c, BoundarySource s) {
    return std::find(c.sources.begin(), c.sources.end(), s) != c.sources.end();
}

namespace {
// Beat period near t: from the grid, or from its tempo when it has a single beat.
std::optional<double> period_at(const audio::BeatGrid& grid, double t) {
    if (auto p = grid.beat_period_at(t)) return p;
    if (grid.tempo && grid.tempo->bpm > 0.0) return 60.0 / grid.tempo->bpm;
    return std::nullopt;
}

void add_sources(Candidate& into, const Candidate& from) {
    for (BoundarySource s : from.sources)
        if (!has_source(into, s)) into.sources.push_back(s);
}

// Distance in beats between two candidates, along the grid where it can.
double gap_beats(const audio::BeatGrid& grid, const Candidate& a, const Candidate& b) {
    if (a.beat && b.beat)
        return std::fabs(static_cast<double>(*b.beat) - static_cast<double>(*a.beat));
    const auto pa = beat_position(grid, a.audio_time_s);
    const auto pb = beat_position(grid, b.audio_time_s);
    if (pa && pb) return std::fabs(*pb - *pa);
    const auto period = period_at(grid, a.audio_time_s);
    return period ? std::fabs(b.audio_time_s - a.audio_time_s) / *period : INFINITY;
}
}  // namespace

std::optional<std::size_t> snap_beat(const audio::BeatGrid& grid, double t, double window_beats) {
    const auto i = grid.nearest_beat(t);
    if (!i) return std::nullopt;
    const auto period = period_at(grid, grid.beats[*i]);
    if (!period) return std::nullopt;
    // A tiny slack so that a candidate exactly on the window's edge is not lost to rounding.
    if (std::fabs(t - grid.beats[*i]) <= window_beats * *period + 1e-9) return i;
    return std::nullopt;
}

std::vector<Candidate> snap_candidates(const audio::BeatGrid& grid,
                                       const std::vector<double>& times, BoundarySource source,
                                       double window_beats, Unsnapped unsnapped) {
    std::vector<Candidate> out;
    out.reserve(times.size());
    for (double t : times) {
        if (const auto b = snap_beat(grid, t, window_beats)) {
            out.push_back({grid.beats[*b], b, {source}});
        } else if (unsnapped == Unsnapped::Keep) {
            out.push_back({t, std::nullopt, {source}});
        }
    }
    return out;
}

std::vector<EqualIntervalStretch> equal_interval_stretches(const audio::BeatGrid& grid,
                                                           const std::vector<double>& t,
                                                           double tolerance_beats,
                                                           int min_intervals,
                                                           bool include_first_step) {
    std::vector<EqualIntervalStretch> out;
    if (t.size() < 3) return out;
    const auto min_n =
        std::max<std::size_t>(2, static_cast<std::size_t>(std::max(1, min_intervals)));
    // The run of intervals [run_start, k) whose neighbours agree covers footsteps run_start .. k.
    std::size_t run_start = 0;
    std::optional<std::size_t> last_end;  // footstep index where the previous stretch ended
    auto close_run = [&](std::size_t end) {
        const std::size_t n = end - run_start;
        if (n < min_n) return;
        EqualIntervalStretch s;
        s.first_landing_s = t[run_start];
        s.interval_s = t[run_start + 1] - t[run_start];
        s.end_s = t[end];
        s.intervals = n;
        s.starts_with_lift = include_first_step && !(last_end && *last_end == run_start);
        s.start_s = s.starts_with_lift ? s.first_landing_s - s.interval_s : s.first_landing_s;
        out.push_back(s);
        last_end = end;
    };
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
        const double prev = t[k] - t[k - 1];
        const double next = t[k + 1] - t[k];
        const auto period = period_at(grid, t[k]);
        const double tol_s = period ? tolerance_beats * *period : 0.0;
        if (std::fabs(next - prev) > tol_s + 1e-9) {
            close_run(k);
            run_start = k;
        }
    }
    close_run(t.size() - 1);
    return out;
}

void remove_inside_stretches(std::vector<Candidate>& candidates,
                             const std::vector<EqualIntervalStretch>& stretches) {
    // Strictly inside, with a millisecond of slack so the stretch's own end footsteps stay.
    constexpr double kEdgeSlackS = 1e-3;
    std::erase_if(candidates, [&](const Candidate& c) {
        if (has_source(c, BoundarySource::EightCount)) return false;
        for (const auto& s : stretches)
            if (c.audio_time_s > s.start_s + kEdgeSlackS && c.audio_time_s < s.end_s - kEdgeSlackS)
                return true;
        return false;
    });
}

std::vector<Candidate> merge_candidates(std::vector<Candidate> c) {
    std::stable_sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) {
        return a.audio_time_s < b.audio_time_s;
    });
    std::vector<Candidate> out;
    for (Candidate& x : c) {
        if (!out.empty()) {
            Candidate& last = out.back();
            const bool same_beat = x.beat && last.beat && *x.beat == *last.beat;
            const bool same_time = std::fabs(x.audio_time_s - last.audio_time_s) < 1e-9;
            if (same_beat || same_time) {
                add_sources(last, x);
                if (!last.beat && x.beat) {
                    last.beat = x.beat;
                    last.audio_time_s = x.audio_time_s;
                }
                continue;
            }
        }
        out.push_back(std::move(x));
    }
    return out;
}

void merge_into_eight_counts(std::vector<Candidate>& candidates, const audio::BeatGrid& grid,
                             double window_beats) {
    if (window_beats <= 0.0) return;
    for (Candidate& e : candidates) {
        if (!has_source(e, BoundarySource::EightCount)) continue;
        for (Candidate& c : candidates) {
            if (&c == &e || c.sources.empty() || has_source(c, BoundarySource::EightCount))
                continue;
            if (gap_beats(grid, e, c) <= window_beats + 1e-9) {
                add_sources(e, c);
                c.sources.clear();  // absorbed
            }
        }
    }
    std::erase_if(candidates, [](const Candidate& c) { return c.sources.empty(); });
}

void move_to_downbeats(std::vector<Candidate>& c, const audio::BeatGrid& grid,
                       double window_beats) {
    if (window_beats <= 0.0 || grid.downbeat_indices.empty()) return;
    for (Candidate& x : c) {
        const auto pos = x.beat ? std::optional<double>(static_cast<double>(*x.beat))
                                : beat_position(grid, x.audio_time_s);
        if (!pos) continue;
        const auto& d = grid.downbeat_indices;
        auto it =
            std::lower_bound(d.begin(), d.end(), static_cast<std::size_t>(std::max(0.0, *pos)));
        std::optional<std::size_t> best;
        double best_gap = INFINITY;
        for (auto j : {it, it == d.begin() ? it : std::prev(it)}) {
            if (j == d.end()) continue;
            const double gap = std::fabs(static_cast<double>(*j) - *pos);
            if (gap < best_gap) best_gap = gap, best = *j;
        }
        if (best && best_gap <= window_beats + 1e-9) {
            x.beat = best;
            x.audio_time_s = grid.beats[*best];
        }
    }
    c = merge_candidates(std::move(c));
}

int support(const Candidate& c) {
    int s = static_cast<int>(c.sources.size()) * 2 + (c.beat ? 1 : 0);
    if (has_source(c, BoundarySource::EightCount)) s += 1000;
    return s;
}

void enforce_min_segment(std::vector<Candidate>& c, const audio::BeatGrid& grid, double min_beats) {
    if (min_beats <= 0.0 || c.size() < 2) return;
    // Snapped boundaries are whole beats apart; the epsilon keeps "exactly min_beats" legal.
    constexpr double kBeatEpsilon = 1e-3;
    std::vector<Candidate> kept;
    for (Candidate& x : c) {
        if (!kept.empty() && gap_beats(grid, kept.back(), x) < min_beats - kBeatEpsilon) {
            if (support(x) > support(kept.back())) kept.back() = std::move(x);
            continue;
        }
        kept.push_back(std::move(x));
    }
    c = std::move(kept);
}

std::vector<Boundary> to_boundaries(const std::vector<Candidate>& candidates,
                                    const Timeline& timeline) {
    std::vector<Boundary> out;
    for (const Candidate& c : candidates) {
        const double t = timeline.to_mocap_s(c.audio_time_s);
        if (!timeline.contains(t)) continue;
        Boundary b;
        b.time_s = t;
        b.audio_time_s = c.audio_time_s;
        b.frame = timeline.nearest_frame(t);
        b.beat = c.beat;
        b.sources = c.sources;
        std::sort(b.sources.begin(), b.sources.end());
        if (!out.empty() &&
            out.back().frame == b.frame) {  // two beats in one frame: keep the first
            continue;
        }
        out.push_back(std::move(b));
    }
    return out;
}

}  // namespace choreoseg::fusion

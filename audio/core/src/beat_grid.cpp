// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/core/beat_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace choreoseg::audio {

namespace {
std::vector<double> pick(const std::vector<double>& beats, const std::vector<std::size_t>& idx) {
    std::vector<double> out;
    out.reserve(idx.size());
    for (std::size_t i : idx) out.push_back(beats.at(i));
    return out;
}

void check_indices(const std::vector<std::size_t>& idx, std::size_t n, const char* what) {
    for (std::size_t k = 0; k < idx.size(); ++k) {
        if (idx[k] >= n) throw std::invalid_argument(std::string(what) + " index out of range");
        if (k > 0 && idx[k] <= idx[k - 1])
            throw std::invalid_argument(std::string(what) + " indices not increasing");
    }
}
}  // namespace

std::vector<double> BeatGrid::downbeat_times() const { return pick(beats, downbeat_indices); }
std::vector<double> BeatGrid::eight_count_times() const { return pick(beats, eight_count_indices); }

std::vector<int> BeatGrid::bar_positions() const {
    std::vector<int> pos(beats.size(), 0);
    if (beats.empty() || meter <= 0) return pos;
    if (downbeat_indices.empty()) {
        for (std::size_t i = 0; i < beats.size(); ++i) pos[i] = static_cast<int>(i % meter) + 1;
        return pos;
    }
    const auto first = static_cast<long>(downbeat_indices.front());
    std::size_t next_db = 0;
    long since_db = 0;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        const auto li = static_cast<long>(i);
        if (li < first) {
            const long back = first - li;  // 1 = the beat just before the first downbeat
            pos[i] = static_cast<int>(((-back % meter) + meter) % meter) + 1;
            continue;
        }
        if (next_db < downbeat_indices.size() && downbeat_indices[next_db] == i) {
            since_db = 0;
            ++next_db;
        }
        pos[i] = static_cast<int>(since_db % meter) + 1;
        ++since_db;
    }
    return pos;
}

std::optional<std::size_t> BeatGrid::nearest_beat(double t_s) const {
    if (beats.empty()) return std::nullopt;
    auto it = std::lower_bound(beats.begin(), beats.end(), t_s);
    if (it == beats.end()) return beats.size() - 1;
    auto i = static_cast<std::size_t>(it - beats.begin());
    if (i > 0 && (t_s - beats[i - 1]) <= (beats[i] - t_s)) return i - 1;
    return i;
}

std::optional<double> BeatGrid::beat_period_at(double t_s) const {
    if (beats.size() < 2) return std::nullopt;
    auto i = *nearest_beat(t_s);
    if (i == 0) return beats[1] - beats[0];
    if (i + 1 >= beats.size()) return beats[i] - beats[i - 1];
    return 0.5 * (beats[i + 1] - beats[i - 1]);
}

void BeatGrid::validate() const {
    if (meter < 1) throw std::invalid_argument("meter must be at least 1");
    for (std::size_t i = 0; i < beats.size(); ++i) {
        if (!std::isfinite(beats[i])) throw std::invalid_argument("beat time not finite");
        if (i > 0 && beats[i] <= beats[i - 1])
            throw std::invalid_argument("beat times not strictly increasing");
    }
    check_indices(downbeat_indices, beats.size(), "downbeat");
    check_indices(eight_count_indices, beats.size(), "eight-count");
    for (std::size_t e : eight_count_indices)
        if (!std::binary_search(downbeat_indices.begin(), downbeat_indices.end(), e))
            throw std::invalid_argument("eight-count start is not a downbeat");
}

void assign_downbeats(BeatGrid& grid, std::size_t first) {
    grid.downbeat_indices.clear();
    if (grid.meter < 1) return;
    for (std::size_t i = first; i < grid.beats.size(); i += static_cast<std::size_t>(grid.meter))
        grid.downbeat_indices.push_back(i);
}

void pin_eight_count(BeatGrid& grid, double count_one_s) {
    const auto given = grid.nearest_beat(count_one_s);
    if (!given || grid.meter < 1) return;
    const auto meter = static_cast<std::size_t>(grid.meter);
    const std::size_t first = *given % meter;
    assign_downbeats(grid, first);
    assign_eight_counts(grid, ((*given - first) / meter) % 2);
}

void assign_eight_counts(BeatGrid& grid, std::size_t phase) {
    grid.eight_count_indices.clear();
    for (std::size_t k = phase; k < grid.downbeat_indices.size(); k += 2)
        grid.eight_count_indices.push_back(grid.downbeat_indices[k]);
}

BeatGrid make_manual_grid(const ManualGridSpec& spec) {
    if (!(spec.bpm > 0.0) || !std::isfinite(spec.bpm))
        throw std::invalid_argument("bpm must be a positive number");
    if (spec.meter < 1) throw std::invalid_argument("meter must be at least 1");
    if (!std::isfinite(spec.first_beat_s)) throw std::invalid_argument("first beat must be finite");
    BeatGrid grid;
    grid.meter = spec.meter;
    grid.tempo = Tempo{spec.bpm, 1.0};
    const double period = 60.0 / spec.bpm;
    // Extend backwards so that a first downbeat given before the first beat still lands on the
    // grid.
    double start = spec.first_beat_s;
    if (spec.first_downbeat_s && *spec.first_downbeat_s < start) {
        start -= std::ceil((start - *spec.first_downbeat_s) / period - 1e-9) * period;
    }
    const auto n = static_cast<long>(std::floor((spec.end_s - start) / period + 1e-9)) + 1;
    for (long k = 0; k < n; ++k) grid.beats.push_back(start + static_cast<double>(k) * period);
    const double db = spec.first_downbeat_s.value_or(spec.first_beat_s);
    std::size_t first = 0;
    if (!grid.beats.empty()) {
        first = *grid.nearest_beat(db);
        // Beats before the first downbeat still get downbeats, one bar earlier each.
        first %= static_cast<std::size_t>(spec.meter);
    }
    assign_downbeats(grid, first);
    // The 8-count starts at the given downbeat: pick the phase that contains it.
    std::size_t phase = 0;
    if (!grid.downbeat_indices.empty()) {
        auto db_idx = *grid.nearest_beat(db);
        auto it = std::find(grid.downbeat_indices.begin(), grid.downbeat_indices.end(), db_idx);
        if (it != grid.downbeat_indices.end())
            phase = static_cast<std::size_t>(it - grid.downbeat_indices.begin()) % 2;
    }
    assign_eight_counts(grid, phase);
    return grid;
}

}  // namespace choreoseg::audio

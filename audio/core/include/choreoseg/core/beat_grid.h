// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid: the one value the audio module hands to motion and fusion.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace choreoseg::audio {

struct Tempo {
    double bpm = 0.0;
    double confidence = 0.0;  // 0 (no evidence) .. 1 (unambiguous periodicity)
};

// All times are audio time: seconds from the first sample of the soundtrack.
// Invariants (checked by validate()): beats strictly increasing; every index in
// downbeat_indices and eight_count_indices is a valid index into beats, strictly
// increasing; every eight-count start is also a downbeat.
struct BeatGrid {
    std::optional<Tempo> tempo;  // nullopt: no beat was heard (silence, noise, a held chord)
    int meter = 4;               // beats per bar
    std::vector<double> beats;
    std::vector<std::size_t> downbeat_indices;
    std::vector<std::size_t> eight_count_indices;

    bool empty() const { return beats.empty(); }
    std::vector<double> downbeat_times() const;
    std::vector<double> eight_count_times() const;

    // Position of each beat in its bar, 1 = downbeat; beats before the first downbeat
    // count back from it (so a pickup beat in 4/4 is 4).
    std::vector<int> bar_positions() const;

    // Index of the beat nearest to t, or nullopt when the grid is empty.
    std::optional<std::size_t> nearest_beat(double t_s) const;

    // Local beat period around t (seconds), from the neighbouring beats; nullopt with < 2 beats.
    std::optional<double> beat_period_at(double t_s) const;

    // Throws std::invalid_argument describing the first broken invariant.
    void validate() const;
};

// A grid built by hand, as the reference paper did: a constant tempo from a first beat.
// first_downbeat_s defaults to first_beat_s; beats run until end_s (inclusive).
struct ManualGridSpec {
    double bpm = 120.0;
    double first_beat_s = 0.0;
    std::optional<double> first_downbeat_s;
    int meter = 4;
    double end_s = 0.0;
};
BeatGrid make_manual_grid(const ManualGridSpec& spec);

// Marks every other downbeat as an 8-count start (two bars of four), beginning at the
// downbeat with index `phase` (0 or 1) among the downbeats.
void assign_eight_counts(BeatGrid& grid, std::size_t phase);

// Marks every `meter`-th beat as a downbeat starting at beat index `first`.
void assign_downbeats(BeatGrid& grid, std::size_t first);

// Re-phases the bars so that the beat nearest count_one_s is a downbeat that starts an
// 8-count: what a dancer who knows where "one" is asks for. Beats and meter stay.
void pin_eight_count(BeatGrid& grid, double count_one_s);

}  // namespace choreoseg::audio

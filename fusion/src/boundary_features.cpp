// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary_features.h"

#include <algorithm>
#include <cmath>
#include "choreoseg/core/median.h"

namespace choreoseg::fusion {

namespace {
// Beats on each side of a candidate whose mean pose and speed are compared: one figure's
// opening against the previous one's close, short enough to stay inside a 4-beat unit.
constexpr int kChangeWindowBeats = 2;
// 8-counts per 32-count phrase: the musical phrase dance music is built from.
constexpr std::size_t kEightCountsPerPhrase = 4;
// The symmetry strength is an angle; this scales it to about 0-1.
constexpr double kSymmetryScaleDeg = 180.0;

bool contains(const std::vector<std::size_t>& sorted, std::size_t i) {
    return std::binary_search(sorted.begin(), sorted.end(), i);
}

}  // namespace

const std::array<std::string_view, kBoundaryFeatureCount>& boundary_feature_names() {
    static const std::array<std::string_view, kBoundaryFeatureCount> names{
        "eight_count", "bar_line",   "phrase_start", "phrase_last_bar", "symmetry",    "symmetry_strength",
        "footstep_rule", "footstep", "repetition",   "pose_change",     "speed_change",
        "triple_meter"};
    return names;
}

ChangeByBeat pose_and_speed_change(const audio::BeatGrid& grid, const Timeline& tl,
                                   const motion::ShapeTrack& shape, int window_beats) {
    ChangeByBeat out{std::vector<double>(grid.beats.size(), -1.0), std::vector<double>(grid.beats.size(), -1.0)};
    const auto frames = static_cast<Eigen::Index>(shape.frame_count());
    if (frames < 2 || window_beats < 1) return out;
    const Eigen::Index dims = shape.positions.cols();
    const Eigen::Index roles = dims / 3;
    // Prefix sums of the shape and of each role's speed (per frame), for window means.
    Eigen::MatrixXd pose_sum = Eigen::MatrixXd::Zero(frames + 1, dims);
    Eigen::MatrixXd speed_sum = Eigen::MatrixXd::Zero(frames + 1, roles);
    for (Eigen::Index f = 0; f < frames; ++f) {
        pose_sum.row(f + 1) = pose_sum.row(f) + shape.positions.row(f).cast<double>();
        const Eigen::Index g = f + 1 < frames ? f + 1 : f - 1;
        for (Eigen::Index r = 0; r < roles; ++r) {
            const double v =
                (shape.positions.block(g, 3 * r, 1, 3) - shape.positions.block(f, 3 * r, 1, 3)).norm() * tl.fps;
            speed_sum(f + 1, r) = speed_sum(f, r) + v;
        }
    }
    std::vector<std::size_t> inside;
    std::vector<Eigen::Index> frame_of;
    for (std::size_t i = 0; i < grid.beats.size(); ++i) {
        const double t = tl.to_mocap_s(grid.beats[i]);
        if (!tl.contains(t)) continue;
        inside.push_back(i);
        frame_of.push_back(std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::lround(t * tl.fps)), 0, frames));
    }
    const auto n = static_cast<std::ptrdiff_t>(inside.size());
    auto mean_rows = [](const Eigen::MatrixXd& sum, Eigen::Index a, Eigen::Index b) -> Eigen::RowVectorXd {
        return (sum.row(b) - sum.row(a)) / static_cast<double>(b - a);
    };
    std::vector<double> pose_raw, speed_raw;
    std::vector<std::size_t> scored;
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const Eigen::Index here = frame_of[static_cast<std::size_t>(k)];
        const Eigen::Index before = k - window_beats >= 0 ? frame_of[static_cast<std::size_t>(k - window_beats)] : 0;
        const Eigen::Index after =
            k + window_beats < n ? frame_of[static_cast<std::size_t>(k + window_beats)] : frames;
        if (here - before < 1 || after - here < 1) continue;  // a take edge: nothing on one side
        pose_raw.push_back((mean_rows(pose_sum, here, after) - mean_rows(pose_sum, before, here)).norm());
        speed_raw.push_back((mean_rows(speed_sum, here, after) - mean_rows(speed_sum, before, here)).norm());
        scored.push_back(inside[static_cast<std::size_t>(k)]);
    }
    const double pose_med = median(pose_raw), speed_med = median(speed_raw);
    for (std::size_t j = 0; j < scored.size(); ++j) {
        out.pose[scored[j]] = pose_med > 0.0 ? pose_raw[j] / pose_med : 0.0;
        out.speed[scored[j]] = speed_med > 0.0 ? speed_raw[j] / speed_med : 0.0;
    }
    return out;
}

std::vector<BoundaryCandidate> boundary_candidates(const audio::BeatGrid& grid, const Timeline& tl,
                                                   const motion::ShapeTrack& shape, const BoundaryEvidence& ev) {
    auto in_take = [&](std::size_t beat) { return beat < grid.beats.size() && tl.contains(tl.to_mocap_s(grid.beats[beat])); };
    auto at_beat = [&](std::size_t beat) {
        BoundaryCandidate c;
        c.beat = beat;
        c.audio_time_s = grid.beats[beat];
        return c;
    };
    std::vector<BoundaryCandidate> out;
    for (std::size_t d : grid.downbeat_indices)
        if (in_take(d)) out.push_back(at_beat(d));
    for (const Candidate& c : ev.cues) {
        if (!c.beat || !in_take(*c.beat)) continue;
        auto it = std::find_if(out.begin(), out.end(), [&](const BoundaryCandidate& b) { return b.beat == *c.beat; });
        if (it == out.end()) {
            out.push_back(at_beat(*c.beat));
            it = std::prev(out.end());
        }
        for (BoundarySource s : c.sources)
            if (std::find(it->sources.begin(), it->sources.end(), s) == it->sources.end()) it->sources.push_back(s);
    }
    std::sort(out.begin(), out.end(), [](const BoundaryCandidate& a, const BoundaryCandidate& b) { return a.beat < b.beat; });

    const ChangeByBeat change = pose_and_speed_change(grid, tl, shape, kChangeWindowBeats);
    const auto& e8 = grid.eight_count_indices;
    for (BoundaryCandidate& c : out) {
        using F = BoundaryFeature;
        auto set = [&](F f, double v) { c.features[static_cast<std::size_t>(f)] = v; };
        const bool eight = contains(e8, c.beat);
        set(F::EightCount, eight ? 1.0 : 0.0);
        set(F::BarLine, contains(grid.downbeat_indices, c.beat) ? 1.0 : 0.0);
        // Position among the grid's 8-counts: the phrase starts at every 4th of them.
        const auto next8 = std::lower_bound(e8.begin(), e8.end(), c.beat);
        const auto k8 = static_cast<std::size_t>(next8 - e8.begin());
        set(F::PhraseStart, eight && k8 % kEightCountsPerPhrase == 0 ? 1.0 : 0.0);
        // The last bar line before the next phrase start: the bar before an 8-count whose index
        // is a multiple of 4.
        const bool next_is_phrase = next8 != e8.end() && k8 % kEightCountsPerPhrase == 0 && !eight;
        const std::size_t meter = static_cast<std::size_t>(std::max(1, grid.meter));
        const bool last_bar = next_is_phrase && *next8 >= meter && *next8 - meter == c.beat;
        set(F::PhraseLastBar, last_bar ? 1.0 : 0.0);
        double sym = 0.0;
        bool has_sym = false;
        for (const auto& [beat, theta] : ev.symmetry)
            if (beat == c.beat) has_sym = true, sym = std::max(sym, std::fabs(theta) / kSymmetryScaleDeg);
        set(F::Symmetry, has_sym ? 1.0 : 0.0);
        set(F::SymmetryStrength, sym);
        set(F::FootstepRule,
            std::find(ev.stretch_start_beats.begin(), ev.stretch_start_beats.end(), c.beat) != ev.stretch_start_beats.end()
                ? 1.0
                : 0.0);
        set(F::Footstep, std::find(c.sources.begin(), c.sources.end(), BoundarySource::Footstep) != c.sources.end() ? 1.0 : 0.0);
        set(F::Repetition, c.beat < ev.repetition.size() ? std::max(0.0, ev.repetition[c.beat]) : 0.0);
        set(F::PoseChange, std::max(0.0, change.pose[c.beat]));
        set(F::SpeedChange, std::max(0.0, change.speed[c.beat]));
        set(F::TripleMeter, grid.meter == 3 ? 1.0 : 0.0);
    }
    return out;
}

}  // namespace choreoseg::fusion

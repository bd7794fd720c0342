// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>

#include "choreoseg/motion/detectors.h"

namespace choreoseg::motion {

namespace {

std::vector<SymmetryRun> runs_of(const std::vector<bool>& symmetric) {
    std::vector<SymmetryRun> runs;
    for (std::size_t f = 0; f < symmetric.size(); ++f) {
        if (runs.empty() || runs.back().symmetric != symmetric[f]) {
            runs.push_back({f, f, symmetric[f]});
        } else {
            runs.back().end_frame = f;
        }
    }
    return runs;
}

// Absorbs the shortest untrusted run into its neighbours until every run is long enough
// (or only one is left): a 3-frame blip inside a long symmetric stretch is noise.
void absorb_short_runs(std::vector<SymmetryRun>& runs, std::size_t min_run_frames) {
    auto length = [](const SymmetryRun& r) { return r.end_frame - r.start_frame + 1; };
    while (runs.size() > 1) {
        std::size_t shortest = 0;
        for (std::size_t i = 1; i < runs.size(); ++i)
            if (length(runs[i]) < length(runs[shortest])) shortest = i;
        if (length(runs[shortest]) >= min_run_frames) break;
        runs[shortest].symmetric = !runs[shortest].symmetric;
        std::vector<SymmetryRun> merged;
        for (const auto& r : runs) {
            if (!merged.empty() && merged.back().symmetric == r.symmetric) {
                merged.back().end_frame = r.end_frame;
            } else {
                merged.push_back(r);
            }
        }
        runs = std::move(merged);
    }
}

// Symmetric only where no asymmetric frame lies within half_window either side.
std::vector<bool> widen_asymmetry(const std::vector<SymmetryRun>& runs, std::size_t n, std::size_t half_window) {
    std::vector<bool> symmetric(n, true);
    for (const auto& r : runs) {
        if (r.symmetric) continue;
        const std::size_t lo = r.start_frame > half_window ? r.start_frame - half_window : 0;
        const std::size_t hi = std::min(n - 1, r.end_frame + half_window);
        for (std::size_t f = lo; f <= hi; ++f) symmetric[f] = false;
    }
    return symmetric;
}

}  // namespace

SymmetryAnalysis detect_symmetry(const Eigen::VectorXd& theta_dif_deg, double threshold_deg, std::size_t min_run_frames,
                                 std::size_t half_window, std::size_t backtrack_max) {
    SymmetryAnalysis out;
    const auto n = static_cast<std::size_t>(theta_dif_deg.size());
    if (n == 0) return out;
    min_run_frames = std::max<std::size_t>(1, min_run_frames);
    std::vector<bool> symmetric(n);
    for (std::size_t f = 0; f < n; ++f) symmetric[f] = theta_dif_deg[static_cast<Eigen::Index>(f)] < threshold_deg;

    // The paper's rule first (untrusted short runs go), then the agreement window on what is
    // left, so a brief asymmetric blip is not widened into a trusted run.
    const auto& d = theta_dif_deg;
    std::vector<SymmetryRun> runs = runs_of(symmetric);
    absorb_short_runs(runs, min_run_frames);
    if (half_window > 0) {
        runs = runs_of(widen_asymmetry(runs, n, half_window));
        absorb_short_runs(runs, min_run_frames);
        // Undo the widening at each switch, so it sits where the trusted asymmetric run
        // itself starts or ends (the paper's candidate frame).
        for (std::size_t i = 1; i < runs.size(); ++i) {
            std::size_t frame = runs[i].symmetric ? runs[i].start_frame - std::min(half_window, runs[i].start_frame)
                                                  : runs[i].start_frame + half_window;
            const std::size_t lo = runs[i - 1].start_frame + 1, hi = runs[i].end_frame;
            if (frame < lo || frame > hi) frame = runs[i].start_frame;  // never reorder runs
            runs[i].start_frame = frame;
            runs[i - 1].end_frame = frame - 1;
        }
    }
    // Move each switch to where the change begins: becoming asymmetric, back down theta_dif
    // to its preceding minimum; becoming symmetric, forward down to the following minimum.
    // Never past the neighbouring switches, so runs keep their order and stay non-empty.
    for (std::size_t i = 1; i < runs.size() && backtrack_max > 0; ++i) {
        std::size_t f = runs[i].start_frame;
        auto at = [&](std::size_t k) { return d[static_cast<Eigen::Index>(k)]; };
        if (!runs[i].symmetric) {
            // Back to the frame just after the preceding minimum (the first frame of the rise).
            const std::size_t limit = std::max(runs[i - 1].start_frame + 1, f > backtrack_max ? f - backtrack_max : 0);
            while (f > limit && f >= 2 && at(f - 2) < at(f - 1)) --f;
        } else {
            // Forward to the following minimum (the first frame the descent has ended).
            const std::size_t limit = std::min(runs[i].end_frame, f + backtrack_max);
            while (f < limit && at(f + 1) < at(f)) ++f;
        }
        runs[i].start_frame = f;
        runs[i - 1].end_frame = f - 1;
    }
    // Backtracking can squeeze a symmetric gap between two asymmetric phrases (both arms pass
    // a rest pose at the seam) to a frame or two: such runs are untrusted like any other.
    absorb_short_runs(runs, min_run_frames);
    out.runs = runs;
    for (std::size_t i = 1; i < runs.size(); ++i)
        out.candidates.push_back({runs[i].start_frame, runs[i].symmetric,
                                  theta_dif_deg[static_cast<Eigen::Index>(runs[i].start_frame)]});
    return out;
}

}  // namespace choreoseg::motion

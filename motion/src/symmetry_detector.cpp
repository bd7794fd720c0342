// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>

#include "choreoseg/motion/detectors.h"

namespace choreoseg::motion {

SymmetryAnalysis detect_symmetry(const Eigen::VectorXd& theta_dif_deg, double threshold_deg, std::size_t min_run_frames) {
    SymmetryAnalysis out;
    const auto n = static_cast<std::size_t>(theta_dif_deg.size());
    if (n == 0) return out;
    min_run_frames = std::max<std::size_t>(1, min_run_frames);
    std::vector<SymmetryRun> runs;
    for (std::size_t f = 0; f < n; ++f) {
        const bool sym = theta_dif_deg[static_cast<Eigen::Index>(f)] < threshold_deg;
        if (runs.empty() || runs.back().symmetric != sym) {
            runs.push_back({f, f, sym});
        } else {
            runs.back().end_frame = f;
        }
    }
    // Absorb the shortest untrusted run into its neighbours until every run is long enough
    // (or only one is left): a 3-frame blip inside a long symmetric stretch is noise.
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
    out.runs = runs;
    for (std::size_t i = 1; i < runs.size(); ++i)
        out.candidates.push_back({runs[i].start_frame, runs[i].symmetric,
                                  theta_dif_deg[static_cast<Eigen::Index>(runs[i].start_frame)]});
    return out;
}

}  // namespace choreoseg::motion

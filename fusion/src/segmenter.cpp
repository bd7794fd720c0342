// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/segmenter.h"

#include <stdexcept>

namespace choreoseg::fusion {

SegmentParams applied_params(Method method, const SegmentParams& params) {
    return method_info(method).paper_values ? paper_params(params) : params;
}

Segmentation segment(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                     const Timeline& tl, Method method, const SegmentParams& params) {
    return segment(grid, mc, tl, method_info(method), params);
}

Segmentation segment(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                     const Timeline& tl, const MethodInfo& method, const SegmentParams& params) {
    grid.validate();
    if (tl.frame_count == 0) throw std::invalid_argument("the take has no frames");
    if (!(tl.fps > 0.0)) throw std::invalid_argument("frame rate must be positive");
    const SegmentParams applied = method.paper_values ? paper_params(params) : params;
    Segmentation s;
    const std::vector<Candidate> c = method.run(MethodInput{grid, mc, tl, applied}, s);
    s.boundaries = to_boundaries(c, tl);
    for (Boundary& b : s.boundaries)  // the learned decision's probability, where it decided
        for (const BoundaryCandidate& x : s.candidates)
            if (x.accepted && b.beat && x.beat == *b.beat) b.confidence = x.probability;
    s.segments = make_segments(s.boundaries, tl, grid);
    return s;
}

}  // namespace choreoseg::fusion

// SPDX-License-Identifier: GPL-3.0-or-later
// Where a repeated stretch of the dance begins or ends. Choreographers build a dance from
// figures they reuse in new orders, so the edge of a repetition (the moves after a beat recur
// elsewhere but the moves before it do not, or the reverse) is a figure boundary. This is the
// motion counterpart of the structure features music segmentation reads from a lag matrix
// (Serra et al., "Unsupervised music structure annotation by time series structure features
// and segment similarity", IEEE Trans. Multimedia 16(5), 2014): here the unit is one beat.
#pragma once

#include <vector>

#include "choreoseg/motion/shape_track.h"

namespace choreoseg::motion {

struct RepetitionParams {
    // Each beat is described by the pose and its velocity at this many evenly spaced instants:
    // four resolve the eighth notes a step lands on, so "the same move" also means the same
    // rhythm.
    int samples_per_beat = 4;
    // Similarity of two beats is exp(-(d / (w * median d))^2) with w this fraction: relative
    // to the take's own spread, so it holds for any body, unit and style of movement. Chosen
    // on the generated sample and the Dance-with-Melody dances together
    // (docs/segmentation-accuracy.md); 0.5 and 1.0 rank the beats almost alike.
    double similarity_width = 0.7;
    // A repeat must lie at least this many beats away: nearer "repeats" are the dance's own
    // pulse (a basic step recurs every bar), not a figure danced again.
    double min_lag_beats = 8.0;
};

// beat_frames: fractional frame positions of consecutive beats, ascending, all inside the
// take. Returns one value per beat in [0, 1]: for beat i the largest change, over every
// partner beat j at least min_lag_beats away, between how alike i and j are and how alike
// i-1 and j-1 are. A beat that starts or ends a repeated stretch scores near 1; a beat inside
// a repeat, or inside moves that never recur, scores near 0. The first beat scores 0 (nothing
// before it to compare), as does every beat of a take with fewer than two beats or
// min_lag_beats + 2 beats in all.
std::vector<double> repetition_change(const ShapeTrack& shape, const std::vector<double>& beat_frames,
                                      const RepetitionParams& params = {});

}  // namespace choreoseg::motion

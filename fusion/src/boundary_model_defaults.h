// SPDX-License-Identifier: GPL-3.0-or-later
// Written by tools/train/fit_boundary_model.py --header; do not edit by hand.
// The shipped weights of okada's boundary decision (boundary_model.h).
// Data: Dance with Melody, all 17 dances (7 in 4/4, 10 waltzes), annotation grid; code at aa20d51.
// L2 0.1 and threshold 0.45 chosen by leave-one-dance-out over them
// (mean of the meters' mean F1 0.845); the out-of-fold figures are in
// docs/segmentation-accuracy.md (tools/accuracy/segmentation_table.py --lodo).
// In-fold F1: C_2 0.76, C_6 0.78, C_7 0.75, R_2 0.75, R_4 0.79, R_5 0.87, R_6 0.73, W_1 0.93, W_2 0.98, W_3 0.92, W_4 0.96, W_5 0.89, W_6 0.93, W_7 0.95, W_8 0.86, W_9 0.96, W_10 0.98.
#pragma once

#include <array>

#include "choreoseg/fusion/boundary_features.h"

namespace choreoseg::fusion::defaults {

inline constexpr const char* kBoundaryModelName = "dwm17-l20.1-t0.45";
inline constexpr double kBias = -8.729523;
// eight_count, bar_line, phrase_start, phrase_last_bar, symmetry, symmetry_strength, footstep_rule, footstep, repetition, pose_change, speed_change, triple_meter
inline constexpr std::array<double, kBoundaryFeatureCount> kWeights{0.230747, 4.165936, 2.455102, 0.533120, -0.093347, -1.245186, -0.437716, 1.306328, 8.047955, -0.289830, 0.703533, 1.554629};
inline constexpr double kLongGapWeight = 0.152820;
inline constexpr double kShortGapWeight = 2.466173;
inline constexpr double kThreshold = 0.450000;

}  // namespace choreoseg::fusion::defaults

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The raised-cosine bump the generated dancer's arm and body cycles are shaped with.

#include <cmath>
#include <numbers>

namespace choreoseg::gen {

// 0 at the cycle's start and end, 1 in its middle, with zero slope at both ends (so a cycle
// joins the next one without a velocity jump).
inline double bump(double u) { return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * u)); }

}  // namespace choreoseg::gen

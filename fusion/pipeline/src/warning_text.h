// SPDX-License-Identifier: GPL-3.0-or-later
// Numbers as the pipeline's warnings and errors print them.
#pragma once

#include <cstdio>
#include <string>

namespace choreoseg::pipeline {

// Fixed point: times to the millisecond by default, scores to two places.
inline std::string fixed_text(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace choreoseg::pipeline

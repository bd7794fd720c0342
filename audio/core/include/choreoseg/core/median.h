// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one median every module uses (periods, scales, noise floors, feature normalisers).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace choreoseg {

// The upper median of the values (v[n/2] once sorted; the mean of the middle two is not
// needed anywhere a median is used here and would cost a second selection). 0 when empty.
inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

}  // namespace choreoseg

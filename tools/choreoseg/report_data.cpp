// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_data.h"

namespace choreoseg::report {

std::vector<int> eight_count_numbers(std::size_t beat_count, const std::vector<std::size_t>& eight_counts) {
    constexpr long kCountsPerPhrase = 8;
    std::vector<int> counts(beat_count, 0);
    const long first = eight_counts.empty() ? 0 : static_cast<long>(eight_counts.front());
    std::size_t next_start = 0;  // index into eight_counts of the next start at or after i
    long anchor = first;
    for (std::size_t i = 0; i < beat_count; ++i) {
        while (next_start < eight_counts.size() && eight_counts[next_start] <= i) {
            anchor = static_cast<long>(eight_counts[next_start]);
            ++next_start;
        }
        const long since = static_cast<long>(i) - anchor;
        // ((since % 8) + 8) % 8 keeps beats before the first start counting back 8, 7, ...
        counts[i] = static_cast<int>(((since % kCountsPerPhrase) + kCountsPerPhrase) % kCountsPerPhrase) + 1;
    }
    return counts;
}

}  // namespace choreoseg::report

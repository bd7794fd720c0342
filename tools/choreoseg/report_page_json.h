// SPDX-License-Identifier: GPL-3.0-or-later
// The report's data as the page's script reads it: times rounded to 0.1 ms, curves and the
// skeleton quantised to 16 bits and base64 encoded (layout in docs/report.md).
#pragma once

#include <nlohmann/json.hpp>

#include "choreoseg/report_data.h"

namespace choreoseg::report {

// Version of the layout below; the page refuses data of another version.
inline constexpr int kPageDataVersion = 1;

nlohmann::json page_json(const ReportData& data);

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// The timeline as a static SVG (`choreoseg plot`): the same lanes and colours as the page.
#pragma once

#include <optional>
#include <string>

#include "choreoseg/report_data.h"

namespace choreoseg::report {

struct SvgOptions {
    std::optional<double> from_s;  // window on the audio clock; default the whole take
    std::optional<double> to_s;
    // 1200 px is a README column at 2x density and a journal figure at 300 dpi across 4 in.
    int width_px = 1200;
};

std::string render_timeline_svg(const ReportData& data, const SvgOptions& options = {});

}  // namespace choreoseg::report

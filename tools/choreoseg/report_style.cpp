// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_style.h"

namespace choreoseg::report {

const std::vector<SourceStyle>& source_styles() {
    static const std::vector<SourceStyle> styles = {
        {"eight_count", "8-count", "#0072B2"},
        {"symmetry", "arm symmetry", "#E69F00"},
        {"footstep", "footstep", "#009E73"},
        {"four_beats", "4 beats", "#56B4E9"},
        {"motion_beat", "motion beat", "#CC79A7"},
        {"repetition", "repetition", "#D55E00"},
        {"bar_line", "bar line", "#999999"},
    };
    return styles;
}

SourceStyle source_style(std::string_view name) {
    for (const auto& s : source_styles())
        if (s.name == name) return s;
    return {name, name, "#777777"};
}

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// Colours and labels shared by the HTML page and the static SVG, so both read the same.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::report {

struct SourceStyle {
    std::string_view name;    // the JSON spelling of a boundary source
    std::string_view label;   // what the legend says
    std::string_view colour;  // CSS colour (Okabe-Ito palette: tells apart under colour blindness)
};

// Every boundary source the fusion module can name, in legend order.
const std::vector<SourceStyle>& source_styles();
// The style of a source; an unknown name gets a neutral grey and its own name as label.
SourceStyle source_style(std::string_view name);

// Lane colours.
inline constexpr std::string_view kEnvelopeColour = "#9aa5b1";
inline constexpr std::string_view kNoveltyColour = "#3d4451";
inline constexpr std::string_view kThetaColour = "#7b3294";
inline constexpr std::string_view kSymmetricRunColour = "#e7d4ee";
inline constexpr std::string_view kLeftFootColour = "#0072B2";
inline constexpr std::string_view kRightFootColour = "#D55E00";
inline constexpr std::string_view kMatchColour = "#1a9850";
inline constexpr std::string_view kMissColour = "#d73027";

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// The self-contained report page: one HTML file with its style, script and data inline.
#pragma once

#include <string>

#include "choreoseg/report_data.h"

namespace choreoseg::report {

// The whole page. Nothing in it reaches the network: the only external reference is the
// audio, by data.audio_src (a relative path or a data: URI).
std::string render_report_html(const ReportData& data);

// Text made safe inside HTML element content and attribute values.
std::string html_escape(const std::string& text);

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// The page's style sheet and script, compiled in (report_page_css.cpp, report_page_js.cpp).
#pragma once

#include <string>

namespace choreoseg::report {

// The script only draws and plays: every boundary, count and match it shows comes from the
// data block the C++ side wrote.
std::string report_page_js();
std::string report_page_css();

}  // namespace choreoseg::report

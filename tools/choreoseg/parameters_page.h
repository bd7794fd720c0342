// SPDX-License-Identifier: GPL-3.0-or-later
// docs/parameters.md, generated from the parameter tables (`choreoseg help-parameters
// --markdown`); a test fails when the committed page differs from this text.
#pragma once

#include <string>

namespace choreoseg::cli {

std::string parameters_markdown();

}  // namespace choreoseg::cli

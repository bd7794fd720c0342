// SPDX-License-Identifier: GPL-3.0-or-later
// Checks for numeric flags whose refusals read like a person wrote them:
// "--bpm: must be greater than 0, got -130" and "--bpm: expects a number, got 'abc'"
// instead of CLI11's "not in range 0.000000 to 1797693134862315708..." (309 digits).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace choreoseg::cli {

// The shortest spelling that reads back as the same number ("0.5", "300", "1e-06"), as a
// range or a default is shown in help and refusals.
std::string shortest_number_text(double x);

CLI::Validator positive_number();      // > 0
CLI::Validator non_negative_number();  // >= 0
CLI::Validator number_in(double lo, double hi);  // lo <= x <= hi

}  // namespace choreoseg::cli

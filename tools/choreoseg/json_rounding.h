// SPDX-License-Identifier: GPL-3.0-or-later
// How numbers look in every JSON file or stream the tool writes: times to 0.1 ms, tempi to
// 0.01 BPM, any other fraction to 6 significant digits; integers as they are. A value is
// judged by the key it sits under (arrays inherit it): keys ending "_s" and the beat lists
// are times, keys containing "bpm" are tempi. So "0.41999999999999993" prints as 0.42 and a
// frame rate of 30.00003 as 30.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace choreoseg::cli {

// 0.1 ms: ten times finer than a frame at 1000 fps and than a 512-sample hop at 44.1 kHz,
// so no time written loses anything a reader could measure.
inline constexpr double kTimeResolutionS = 1e-4;
// 0.01 BPM: a tempo error of 0.01 BPM drifts 1 ms only after about 60 beats at 120 BPM.
inline constexpr int kBpmDecimals = 2;
// Scores, confidences, frame rates: 6 digits keep every difference a person would read.
inline constexpr int kOtherSignificantDigits = 6;

double round_time_s(double t_s);
double round_bpm(double bpm);
double round_other(double v);

// `j` with every non-integer number rounded by the rule of its key.
nlohmann::json rounded_for_output(const nlohmann::json& j);

// rounded_for_output(j), indented by two, with a final newline: what every writer writes.
std::string json_output_text(const nlohmann::json& j);

}  // namespace choreoseg::cli

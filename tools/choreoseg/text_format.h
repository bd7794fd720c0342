// SPDX-License-Identifier: GPL-3.0-or-later
// `--format text`: a short table a person reads at a terminal, made from the same JSON the
// command would print, so the two never disagree. Times in seconds to the millisecond.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace choreoseg::cli {

// The beats JSON: tempo, meter, beat count and span, tracker.
std::string grid_text(const nlohmann::json& grid);

// The segment JSON: the take, tempo and meter, method, then one row per segment
// (start, end, beats, why: the cues behind the boundary that starts it).
std::string segments_text(const nlohmann::json& report);

// The inspect JSON: file, frames, fps, body map, detector candidate counts, warnings.
std::string inspect_text(const nlohmann::json& inspect);

// The --format a command uses when none is given: text when its result goes to a terminal
// (no -o, stdout a terminal), json otherwise, so pipes and scripts keep getting JSON.
std::string default_format(const std::string& output_path);

// True when `output_path` means stdout and stdout is a terminal.
bool writes_to_terminal(const std::string& output_path);

}  // namespace choreoseg::cli

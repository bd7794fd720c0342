// SPDX-License-Identifier: GPL-3.0-or-later
// Writing a piece's truth: the GTZAN-style beats file and a JSON whose keys are a superset
// of `choreoseg beats` output (so the truth can be fed wherever a predicted grid goes).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "gen/music_synth.h"

namespace choreoseg::gen {

// One line per beat: "time<TAB>position_in_bar" (1 = downbeat), times with 6 decimals.
std::string beats_file_text(const audio::BeatGrid& grid);

// {"audio": {"path","sample_rate","channels","duration_s"}, "tempo": {"bpm","confidence"}|null,
//  "meter" (4 when beatless), "beats", "downbeats", "eight_counts", "first_beat_s"|null,
//  "tempo_curve": {"kind","bpm","bpm_end","change_start_s","change_end_s"}|null,
//  "has_beats", "phrase_accent", "description", "spec": {...}|null, "tracker": "truth"}
nlohmann::json truth_json(const MusicTruth& truth, const std::string& audio_path);

// Times are rounded to the microsecond in every file we write, so text and JSON agree.
double round_us(double t_s);

}  // namespace choreoseg::gen

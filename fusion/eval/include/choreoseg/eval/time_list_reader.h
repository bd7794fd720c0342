// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a list of event times (beats, downbeats, boundaries) from the text formats truth and
// predictions come in, for `choreoseg eval`:
//   - one time per line                                  (mir_eval / MIREX event files)
//   - `time<TAB or spaces>position`, position 1 = downbeat (GTZAN / Ballroom .beats)
//   - `start<TAB>end<TAB>label`                           (Audacity label track; start is used)
//   - CSV whose header has a `time_s` column, optionally `position`; or a table of segments
//     with `start_time_s` (and `end_time_s`): the starts, then the last segment's end
//   - JSON: an array of numbers or of objects with "time_s", or an object holding such an
//     array under a key (default "beats"), e.g. `choreoseg beats` output; its "downbeats"
//     array and "tempo": {"bpm"} are read too.
// Lines starting with '#' and blank lines are skipped in the line formats.
// Errors are one line, "PATH:LINE: problem" (PATH alone when no line applies).
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::fusion {

class TimeListError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class TimeListFormat { Lines, Positions, Labels, Csv, Json };

// "lines", "positions", "labels", "csv", "json".
const char* format_name(TimeListFormat f);

struct TimeListOptions {
    // JSON objects hold their event list under this key ("beats"; "boundaries" for eval boundaries).
    std::string json_key = "beats";
    // Objects in a JSON list hold their time under this key; "audio_time_s" reads a segment
    // JSON's boundaries on the audio clock instead of the mocap clock.
    std::string json_time_field = "time_s";
    // Times before this are refused. Events of a recording start at 0; boundaries on the audio
    // clock of a take that starts before its music may lie before it.
    double min_time_s = 0.0;
    // Beat lists must increase (a step back is a typo that would corrupt every metric); a set
    // of boundaries written by hand may come in any order, so it can be sorted instead, exact
    // repeats dropped.
    bool sort_times = false;
    // Files beyond this size are refused before reading: an annotation is kilobytes, and a
    // mistaken argument (an audio file, a disk image) must not be slurped into memory.
    std::size_t max_file_bytes = std::size_t{64} << 20;
    // A longer line is not an annotation; refusing it keeps errors short and memory bounded.
    std::size_t max_line_bytes = std::size_t{1} << 16;
    // Times beyond a week are a unit mistake (milliseconds or samples given as seconds).
    double max_time_s = 7.0 * 24 * 3600;
    // JSON nesting deeper than this is refused before parsing (no annotation nests deeper than 4).
    int max_json_depth = 32;
};

struct TimeList {
    TimeListFormat format = TimeListFormat::Lines;
    std::vector<double> times;  // seconds, finite, >= min_time_s, strictly increasing
    // Present when the file marks downbeats (positions, a CSV `position` column, JSON
    // "downbeats"); always a subset of `times` for the positional formats.
    std::optional<std::vector<double>> downbeats;
    std::optional<double> bpm;  // JSON "tempo": {"bpm": N}; absent or null tempo -> nullopt
};

// Parses `text`; `name` is used in messages (normally the path).
TimeList parse_time_list(std::string_view text, const std::string& name,
                         const TimeListOptions& options = {});

// Reads and parses the file at `path`; TimeListError names the path when it cannot.
TimeList read_time_list(const std::string& path, const TimeListOptions& options = {});

// A tempo file holding one positive number of beats per minute (GTZAN's .bpm), '#' comments
// allowed. TimeListError "PATH:LINE: problem" otherwise.
double parse_bpm_text(std::string_view text, const std::string& name);
double read_bpm_file(const std::string& path);

}  // namespace choreoseg::fusion

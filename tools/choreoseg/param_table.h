// SPDX-License-Identifier: GPL-3.0-or-later
// A tunable declared once: one row per struct member gives its flag, its JSON key, its unit,
// the values it may take and a one-line reason. The flags with their range checks and help,
// the "parameters" echo and docs/parameters.md are all read from the rows, and each default
// is the struct's own member initialiser, so no value or name is written twice.
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <variant>

namespace choreoseg::cli {

// The member a row sets: a number, a count or a switch.
using ParamField = std::variant<double*, int*, bool*>;

// Allowed values, both ends included unless `above_min` (then min itself is refused).
struct ParamRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool above_min = false;
};

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();
inline constexpr ParamRange kAnySwitch{};
inline constexpr ParamRange kZeroOrMore{0.0, kNoLimit};
inline constexpr ParamRange kAboveZero{0.0, kNoLimit, true};

template <class Params>
struct ParamRow {
    const char* flag;  // without the dashes: "snap-window-beats"
    const char* key;   // the JSON key: "snap_window_beats"
    const char* unit;  // "beats", "s", "deg", "count", "on/off", ...
    ParamField (*field)(Params&);
    ParamRange range;
    const char* reason;  // one line: what it does and why it has its default
    // Which part of the algorithm reads it, where the table's users do not all read every row
    // (segment_params_cli.h: SegmentParamReader); 0: every user.
    int reader = 0;
};

// One algorithm's rows, under the heading its reference section gets.
template <class Params>
struct ParamTable {
    const char* title;
    const char* intro;  // which commands read it, one sentence
    std::span<const ParamRow<Params>> rows;
};

// The CLI11 check of a range ("--x: must be 0 to 0.5, got 0.7"); none for a switch.
CLI::Validator range_check(const ParamRange& range);
// "0 to 0.5", "0 or more", "more than 0", "on or off".
std::string range_text(const ParamRange& range, const ParamField& field);
// The value as the JSON echo holds it (a bool, an int or a double).
nlohmann::json field_json(const ParamField& field);
// "0.25", "2", "on": how the reference page shows a default.
std::string field_text(const ParamField& field);

// A switch's flags: "--x,!--no-x" (CLI11's spelling of a flag with its negation).
std::string switch_flag_names(const char* flag);
// The switch's reason with its default: "... (default: on)".
std::string switch_help(const char* reason, bool default_on);

template <class Params>
void add_param_options(CLI::App* cmd, const ParamTable<Params>& table, Params& p, const std::string& group = "") {
    for (const auto& row : table.rows) {
        const ParamField field = row.field(p);
        CLI::Option* o = nullptr;
        if (bool* const* on = std::get_if<bool*>(&field)) {
            o = cmd->add_flag(switch_flag_names(row.flag), **on, switch_help(row.reason, **on));
        } else {
            o = std::visit([&](auto* v) { return cmd->add_option(std::string("--") + row.flag, *v, row.reason); },
                           field);
            o->check(range_check(row.range));
            o->capture_default_str();
        }
        if (!group.empty()) o->group(group);
    }
}

template <class Params>
nlohmann::json param_json(const ParamTable<Params>& table, const Params& p) {
    Params copy = p;
    nlohmann::json j = nlohmann::json::object();
    for (const auto& row : table.rows) j[row.key] = field_json(row.field(copy));
    return j;
}

template <class Params>
nlohmann::ordered_json param_json_ordered(const ParamTable<Params>& table, const Params& p) {
    Params copy = p;
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& row : table.rows) j[row.key] = nlohmann::ordered_json(field_json(row.field(copy)));
    return j;
}

// The table's section of docs/parameters.md: a heading, the intro, one table row per tunable.
std::string param_markdown_header(const char* title, const char* intro);
// "`--x`", or "`--x`, `--no-x`" for a switch.
std::string param_flag_cell(const char* flag, const ParamField& field);
std::string param_markdown_row(const std::string& flag_cell, const char* key, const char* unit,
                               const std::string& range, const std::string& default_text, const char* reason);

template <class Params>
std::string param_markdown(const ParamTable<Params>& table) {
    Params defaults;
    std::string out = param_markdown_header(table.title, table.intro);
    for (const auto& row : table.rows) {
        const ParamField f = row.field(defaults);
        out += param_markdown_row(param_flag_cell(row.flag, f), row.key, row.unit, range_text(row.range, f), field_text(f), row.reason);
    }
    return out;
}

}  // namespace choreoseg::cli

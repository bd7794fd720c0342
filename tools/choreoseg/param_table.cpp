// SPDX-License-Identifier: GPL-3.0-or-later
#include "param_table.h"

#include <charconv>
#include <cmath>

#include "number_checks.h"

namespace choreoseg::cli {

CLI::Validator range_check(const ParamRange& r) {
    const bool low = std::isfinite(r.min), high = std::isfinite(r.max);
    if (low && high) return number_in(r.min, r.max);
    if (low && r.min == 0.0 && r.above_min) return positive_number();
    if (low && r.min == 0.0) return non_negative_number();
    return CLI::Validator();  // every declared range is one of the above (param_table_test)
}

std::string range_text(const ParamRange& r, const ParamField& field) {
    if (std::holds_alternative<bool*>(field)) return "on or off";
    const bool low = std::isfinite(r.min), high = std::isfinite(r.max);
    if (low && high) return shortest_number_text(r.min) + " to " + shortest_number_text(r.max);
    if (low) return (r.above_min ? "more than " : "") + shortest_number_text(r.min) + (r.above_min ? "" : " or more");
    return "any";
}

nlohmann::json field_json(const ParamField& field) {
    return std::visit([](auto* v) { return nlohmann::json(*v); }, field);
}

std::string field_text(const ParamField& field) {
    if (const auto* b = std::get_if<bool*>(&field)) return **b ? "on" : "off";
    if (const auto* i = std::get_if<int*>(&field)) return std::to_string(**i);
    return shortest_number_text(*std::get<double*>(field));
}

std::string switch_flag_names(const char* flag) {
    return std::string("--") + flag + ",!--no-" + flag;
}

std::string switch_help(const char* reason, bool default_on) {
    return std::string(reason) + (default_on ? " (default: on)" : " (default: off)");
}

std::string param_markdown_header(const char* title, const char* intro) {
    return std::string("## ") + title + "\n\n" + intro +
           "\n\n| Flag | JSON key | Unit | Range | Default | Why |\n|---|---|---|---|---|---|\n";
}

std::string param_flag_cell(const char* flag, const ParamField& field) {
    const std::string on = std::string("`--") + flag + "`";
    return std::holds_alternative<bool*>(field) ? on + ", `--no-" + flag + "`" : on;
}

std::string param_markdown_row(const std::string& flag_cell, const char* key, const char* unit,
                               const std::string& range, const std::string& default_text, const char* reason) {
    return "| " + flag_cell + " | `" + key + "` | " + unit + " | " + range + " | " + default_text + " | " + reason +
           " |\n";
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
#include "json_rounding.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace choreoseg::cli {

namespace {

using nlohmann::json;

enum class Rule { Time, Bpm, Other };

// Through decimal text, so the double written is the one nearest the rounded decimal
// (multiplying by the step would give 0.42000000000000004 back).
double via_text(const char* format, int digits, double v) {
    if (!std::isfinite(v)) return v;
    char buf[64];
    std::snprintf(buf, sizeof buf, format, digits, v);
    const double r = std::strtod(buf, nullptr);
    return r == 0.0 ? 0.0 : r;  // no "-0.0" for a tiny negative
}

// Decimal places of kTimeResolutionS (1e-4 -> 4).
int time_decimals() { return static_cast<int>(std::lround(-std::log10(kTimeResolutionS))); }

bool ends_with(std::string_view s, std::string_view tail) {
    return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

Rule rule_for(std::string_view key, Rule inherited) {
    if (key.empty()) return inherited;
    if (key.find("bpm") != std::string_view::npos) return Rule::Bpm;
    if (ends_with(key, "_s") || key == "beats" || key == "downbeats" || key == "eight_counts" || key == "times")
        return Rule::Time;
    return Rule::Other;
}

double apply(Rule r, double v) {
    switch (r) {
        case Rule::Time: return round_time_s(v);
        case Rule::Bpm: return round_bpm(v);
        case Rule::Other: return round_other(v);
    }
    return v;
}

void round_in_place(json& j, Rule rule) {
    if (j.is_number_float()) {
        j = apply(rule, j.get<double>());
    } else if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) round_in_place(it.value(), rule_for(it.key(), Rule::Other));
    } else if (j.is_array()) {
        for (auto& x : j) round_in_place(x, rule);
    }
}

}  // namespace

double round_time_s(double t_s) { return via_text("%.*f", time_decimals(), t_s); }
double round_bpm(double bpm) { return via_text("%.*f", kBpmDecimals, bpm); }
double round_other(double v) { return via_text("%.*g", kOtherSignificantDigits, v); }

json rounded_for_output(const json& j) {
    json out = j;
    round_in_place(out, Rule::Other);
    return out;
}

std::string json_output_text(const json& j) { return rounded_for_output(j).dump(2) + "\n"; }

}  // namespace choreoseg::cli

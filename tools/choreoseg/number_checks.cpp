// SPDX-License-Identifier: GPL-3.0-or-later
#include "number_checks.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "choreoseg/core/quote_input.h"

namespace choreoseg::cli {

std::string shortest_number_text(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

namespace {


std::optional<double> parse_number(const std::string& s) {
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// `refusal` says what is wrong with a number, or returns empty when it is fine.
template <class Refusal>
CLI::Validator number_check(std::string description, Refusal refusal) {
    return CLI::Validator(
        [refusal](std::string& s) -> std::string {
            const auto v = parse_number(s);
            if (!v) return "expects a number, got " + quote_input(s);
            const std::string why = refusal(*v);
            return why.empty() ? std::string() : why + ", got " + s;
        },
        std::move(description));
}

}  // namespace

CLI::Validator positive_number() {
    return number_check("POSITIVE", [](double v) { return v > 0.0 ? "" : std::string("must be greater than 0"); });
}

CLI::Validator non_negative_number() {
    return number_check("NONNEGATIVE", [](double v) { return v >= 0.0 ? "" : std::string("must be 0 or more"); });
}

CLI::Validator number_in(double lo, double hi) {
    const std::string range = shortest_number_text(lo) + " to " + shortest_number_text(hi);
    return number_check("[" + range + "]", [lo, hi, range](double v) {
        return v >= lo && v <= hi ? std::string() : "must be " + range;
    });
}

}  // namespace choreoseg::cli

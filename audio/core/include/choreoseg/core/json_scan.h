// SPDX-License-Identifier: GPL-3.0-or-later
// Scans of JSON text that every JSON reader does before (or after) handing it to the
// parser: where a byte lies, and whether the nesting stays within a limit. Header-only and
// beside input_limits.h for the same reason: every reader's module links the core.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace choreoseg {

// The 1-based line of a byte offset (nlohmann reports parse errors by byte).
inline std::size_t line_of_byte(std::string_view text, std::size_t byte) {
    byte = std::min(byte, text.size());
    return 1 + static_cast<std::size_t>(
                   std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

// The offset of the first '[' or '{' outside strings nested deeper than max_depth, or
// nullopt. A file of a million '[' is refused this way before the parser allocates a value
// per level.
inline std::optional<std::size_t> json_too_deep_at(std::string_view text, int max_depth) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

// The reason in a JSON parser's exception text, for a one-line error that names the line
// itself: without nlohmann's "[json.exception.parse_error.101] parse error at line L, column
// C: " prefix (or any "[json.exception...] " tag), without its "; last read: '...'" tail (raw
// input: control characters, or a token megabytes long), and at most max_chars long.
inline std::string json_error_reason(std::string_view what, std::size_t max_chars = 120) {
    if (const auto col = what.find("column"); col != std::string_view::npos) {
        if (const auto colon = what.find(": ", col); colon != std::string_view::npos) what = what.substr(colon + 2);
    } else if (const auto tag = what.find("] "); tag != std::string_view::npos) {
        what = what.substr(tag + 2);
    }
    if (const auto last = what.find("; last read"); last != std::string_view::npos) what = what.substr(0, last);
    std::string out(what.substr(0, max_chars));
    if (what.size() > max_chars) out += "...";
    return out;
}

}  // namespace choreoseg

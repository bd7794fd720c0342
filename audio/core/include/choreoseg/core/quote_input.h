// SPDX-License-Identifier: GPL-3.0-or-later
// How every reader quotes its input in an error message: the text is shown as far as it is
// printable UTF-8; control characters and bytes that are not UTF-8 appear as \xNN (and a
// backslash as \\), so an error line is always valid UTF-8 and one line long, whatever
// bytes the file held. Header-only: the audio, motion and fusion readers and the CLI share it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace choreoseg {

namespace detail {

// Length of the valid UTF-8 sequence starting at s[i] (1-4), or 0 when the bytes there are
// not one (overlong forms, surrogates and code points past U+10FFFF included).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = b(i);
    if (c < 0x80) return 1;
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) n = 3;
    else if (c == 0xED) n = 3, hi = 0x9F;
    else if (c >= 0xEE && c <= 0xEF) n = 3;
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else if (c == 0xF4) n = 4, hi = 0x8F;
    else return 0;
    if (i + n > s.size()) return 0;
    if (b(i + 1) < lo || b(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
    return n;
}

inline void append_hex_byte(std::string& out, unsigned char c) {
    constexpr const char* kHex = "0123456789abcdef";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xF];
}

}  // namespace detail

// `s` with every control character (C0, DEL, C1) and every byte outside valid UTF-8
// written as \xNN and (unless escape_backslash is false: a message already made of quoted
// parts) backslashes doubled; at most max_chars characters of input are shown, then "...".
inline std::string printable_text(std::string_view s, std::size_t max_chars = std::string_view::npos,
                                  bool escape_backslash = true) {
    std::string out;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < s.size();) {
        if (shown++ == max_chars) {
            out += "...";
            break;
        }
        const std::size_t n = detail::utf8_sequence_length(s, i);
        const auto c = static_cast<unsigned char>(s[i]);
        const bool c1_control = n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0;
        if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7F)) || c1_control) {
            if (c1_control) {
                detail::append_hex_byte(out, c);
                detail::append_hex_byte(out, static_cast<unsigned char>(s[i + 1]));
                i += 2;
            } else {
                detail::append_hex_byte(out, c);
                ++i;
            }
            continue;
        }
        if (c == '\\' && escape_backslash) {
            out += "\\\\";
        } else {
            out.append(s.substr(i, n));
        }
        i += n;
    }
    return out;
}

// A piece of input inside an error message: 'text' made printable, cut after
// kMaxQuotedChars characters so the message stays one readable line.
inline constexpr std::size_t kMaxQuotedChars = 40;
inline std::string quote_input(std::string_view s, std::size_t max_chars = kMaxQuotedChars) {
    // Built by append: GCC 12 warns falsely (-Wrestrict) on chained operator+ here.
    std::string out = "'";
    out.append(printable_text(s, max_chars));
    out.push_back('\'');
    return out;
}

}  // namespace choreoseg

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_encoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace choreoseg::report {

namespace {
constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int decode_char(char c) {
    const auto pos = kAlphabet.find(c);
    if (pos == std::string_view::npos) throw std::invalid_argument("base64: invalid character");
    return static_cast<int>(pos);
}
}  // namespace

std::string base64_encode(std::string_view bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += kAlphabet[v & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string base64_decode(std::string_view text) {
    if (text.size() % 4 != 0) throw std::invalid_argument("base64: length is not a multiple of 4");
    std::string out;
    out.reserve(text.size() / 4 * 3);
    for (std::size_t i = 0; i < text.size(); i += 4) {
        const bool pad2 = text[i + 2] == '=';
        const bool pad3 = text[i + 3] == '=';
        if ((pad2 && !pad3) || ((pad2 || pad3) && i + 4 != text.size()))
            throw std::invalid_argument("base64: padding in the middle");
        const unsigned v = (decode_char(text[i]) << 18) | (decode_char(text[i + 1]) << 12) |
                           (pad2 ? 0 : decode_char(text[i + 2]) << 6) | (pad3 ? 0 : decode_char(text[i + 3]));
        out += static_cast<char>((v >> 16) & 255);
        if (!pad2) out += static_cast<char>((v >> 8) & 255);
        if (!pad3) out += static_cast<char>(v & 255);
    }
    return out;
}

QuantisedInt16 quantise_int16(const std::vector<float>& values, double origin) {
    constexpr double kMaxQ = 32767.0;
    QuantisedInt16 out;
    out.origin = origin;
    double extent = 0.0;
    for (float v : values)
        if (std::isfinite(v)) extent = std::max(extent, std::abs(static_cast<double>(v) - origin));
    out.scale = extent > 0.0 ? extent / kMaxQ : 1.0;
    out.q.reserve(values.size());
    for (float v : values) {
        // A value that is not a number (a lost marker) is drawn at the origin, not undefined.
        const double q = std::isfinite(v) ? std::round((static_cast<double>(v) - origin) / out.scale) : 0.0;
        out.q.push_back(static_cast<std::int16_t>(std::clamp(q, -kMaxQ, kMaxQ)));
    }
    return out;
}

std::string int16_base64(const std::vector<std::int16_t>& q) {
    std::string bytes;
    bytes.reserve(q.size() * 2);
    for (std::int16_t v : q) {
        const auto u = static_cast<std::uint16_t>(v);
        bytes += static_cast<char>(u & 0xff);
        bytes += static_cast<char>(u >> 8);
    }
    return base64_encode(bytes);
}

std::vector<std::uint16_t> quantise_uint16(const std::vector<double>& values, double lo, double hi) {
    constexpr double kMaxQ = 65535.0;
    std::vector<std::uint16_t> q;
    q.reserve(values.size());
    const double span = hi > lo ? hi - lo : 1.0;
    for (double v : values) {
        const double x = std::isfinite(v) ? std::round((v - lo) / span * kMaxQ) : 0.0;
        q.push_back(static_cast<std::uint16_t>(std::clamp(x, 0.0, kMaxQ)));
    }
    return q;
}

std::string uint16_base64(const std::vector<std::uint16_t>& q) {
    std::string bytes;
    bytes.reserve(q.size() * 2);
    for (std::uint16_t u : q) {
        bytes += static_cast<char>(u & 0xff);
        bytes += static_cast<char>(u >> 8);
    }
    return base64_encode(bytes);
}

}  // namespace choreoseg::report

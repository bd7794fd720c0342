// SPDX-License-Identifier: GPL-3.0-or-later
// Compact encodings for the report page: base64 and quantised little-endian integer arrays,
// so a 70 s take's skeleton fits in a few hundred kilobytes instead of megabytes of JSON.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::report {

std::string base64_encode(std::string_view bytes);
// Throws std::invalid_argument on characters outside the alphabet or a bad length.
std::string base64_decode(std::string_view text);

// Values mapped linearly onto int16: value = origin + scale * q. scale is chosen so the
// largest |value - origin| lands on 32767; the error is at most scale / 2.
struct QuantisedInt16 {
    double origin = 0.0;
    double scale = 1.0;
    std::vector<std::int16_t> q;
};
QuantisedInt16 quantise_int16(const std::vector<float>& values, double origin);
// The q values as little-endian bytes, base64 encoded (what the page's Int16Array reads).
std::string int16_base64(const std::vector<std::int16_t>& q);

// Values in [lo, hi] mapped onto 0..65535 (clamped), for series drawn as curves.
std::vector<std::uint16_t> quantise_uint16(const std::vector<double>& values, double lo, double hi);
std::string uint16_base64(const std::vector<std::uint16_t>& q);

}  // namespace choreoseg::report

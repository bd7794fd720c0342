// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/c3d_reader.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <utility>

#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

namespace {

// The file is a sequence of 512-byte blocks, numbered from 1 (C3D.org user guide, ch. 2).
constexpr std::size_t kBlockBytes = 512;
// Byte 2 of every C3D file.
constexpr std::uint8_t kHeaderKey = 0x50;
// The parameter section opens with 4 bytes: two reserved, the block count, the processor type.
constexpr std::size_t kParameterPreambleBytes = 4;
// x, y, z and the residual/camera word per point and frame.
constexpr std::size_t kWordsPerPoint = 4;
// TRIAL:ACTUAL_*_FIELD store a frame number as two unsigned 16-bit words, low first, for
// takes longer than the header's 16-bit frame numbers can count.
constexpr std::uint32_t kWordRange = 65536;

std::string hex_byte(unsigned v) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02x", v & 0xffu);
    return buf;
}

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// A name from the file, safe to quote in a one-line error: control bytes become '?'.
std::string printable_upper(std::string_view s) {
    std::string out = upper(std::string(s));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return out;
}

std::string trimmed(std::string_view s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    return std::string(s);
}

// Bounds-checked reads in the file's byte order and number format.
class Bytes {
public:
    Bytes(std::string_view data, const std::string& name) : data_(data), name_(name) {}

    void set_processor(C3dProcessor p) { processor_ = p; }
    std::size_t size() const { return data_.size(); }
    const std::string& name() const { return name_; }

    // Throws when [at, at + n) is not inside the file.
    void need(std::size_t at, std::size_t n, const std::string& what) const {
        if (at > data_.size() || n > data_.size() - at)
            throw ParseError(name_, what + " (bytes " + std::to_string(at) + "-" + std::to_string(at + n) +
                                        ") runs past the end of the file (" + std::to_string(data_.size()) +
                                        " bytes)");
    }
    std::uint8_t u8(std::size_t at) const { return static_cast<std::uint8_t>(data_[at]); }
    std::int8_t i8(std::size_t at) const { return static_cast<std::int8_t>(u8(at)); }
    std::uint16_t u16(std::size_t at) const {
        const unsigned a = u8(at), b = u8(at + 1);
        return static_cast<std::uint16_t>(processor_ == C3dProcessor::Mips ? (a << 8) | b : (b << 8) | a);
    }
    std::int16_t i16(std::size_t at) const { return static_cast<std::int16_t>(u16(at)); }
    float f32(std::size_t at) const {
        const std::uint32_t b0 = u8(at), b1 = u8(at + 1), b2 = u8(at + 2), b3 = u8(at + 3);
        switch (processor_) {
            case C3dProcessor::Mips:
                return std::bit_cast<float>((b0 << 24) | (b1 << 16) | (b2 << 8) | b3);
            case C3dProcessor::Dec:
                // VAX F: two little-endian 16-bit words, the sign/exponent word first, with an
                // exponent bias of 128 and a 0.1m mantissa: IEEE with the words swapped, / 4.
                return std::bit_cast<float>((b1 << 24) | (b0 << 16) | (b3 << 8) | b2) / 4.0f;
            case C3dProcessor::Intel:
                break;
        }
        return std::bit_cast<float>((b3 << 24) | (b2 << 16) | (b1 << 8) | b0);
    }
    std::string_view text(std::size_t at, std::size_t n) const { return data_.substr(at, n); }

private:
    std::string_view data_;
    const std::string& name_;
    C3dProcessor processor_ = C3dProcessor::Intel;
};

struct Parameter {
    int type = 0;                    // -1 char, 1 byte, 2 int16, 4 float
    std::vector<std::size_t> dims;   // empty for a scalar
    std::size_t data_at = 0;         // byte offset of the values, all inside the file
    std::size_t element_count = 0;

    std::size_t element_bytes() const { return static_cast<std::size_t>(std::abs(type)); }
};

// Parameters by "GROUP:NAME", upper case.
using Parameters = std::map<std::string, Parameter>;

Parameters read_parameters(const Bytes& b, std::size_t section_at) {
    std::map<int, std::string> group_names;
    std::vector<std::pair<int, std::pair<std::string, Parameter>>> params;  // group id, name, value
    std::size_t at = section_at + kParameterPreambleBytes;
    while (true) {
        const std::string where = "parameter record at byte " + std::to_string(at);
        b.need(at, 2, where);
        const std::size_t name_len = static_cast<std::size_t>(std::abs(static_cast<int>(b.i8(at))));
        const int group = b.i8(at + 1);
        if (name_len == 0) break;  // the section's end marker
        b.need(at + 2, name_len + 2, where);
        const std::string name = printable_upper(b.text(at + 2, name_len));
        const std::size_t offset_at = at + 2 + name_len;
        const int offset = b.i16(offset_at);  // to the next record, from this word
        if (offset < 0)
            throw ParseError(b.name(), where + " (" + name + ") points backwards to the next record (offset " +
                                           std::to_string(offset) + ")");
        if (group < 0) {
            group_names[-group] = name;
        } else if (group > 0) {
            std::size_t k = offset_at + 2;
            b.need(k, 2, where + " (" + name + ")");
            Parameter p;
            p.type = b.i8(k);
            if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
                throw ParseError(b.name(), where + " (" + name + ") has data type " + std::to_string(p.type) +
                                               " (expected -1, 1, 2 or 4)");
            const std::size_t ndims = b.u8(k + 1);
            b.need(k + 2, ndims, where + " (" + name + ") dimensions");
            p.element_count = 1;
            for (std::size_t d = 0; d < ndims; ++d) {
                p.dims.push_back(b.u8(k + 2 + d));
                p.element_count *= p.dims.back();  // at most 255^255 would overflow: bounded below
                if (p.element_count > b.size()) break;
            }
            p.data_at = k + 2 + ndims;
            if (p.element_count > b.size()) p.element_count = b.size() + 1;  // fails the check below
            b.need(p.data_at, p.element_count * p.element_bytes(), where + " (" + name + ") values");
            params.push_back({group, {name, std::move(p)}});
        }
        if (offset == 0) break;  // the last record
        at = offset_at + static_cast<std::size_t>(offset);
    }
    Parameters out;
    for (auto& [group, np] : params) {
        const auto g = group_names.find(group);
        if (g != group_names.end()) out.emplace(g->second + ":" + np.first, std::move(np.second));
    }
    return out;
}

const Parameter* find(const Parameters& ps, const char* key) {
    const auto it = ps.find(key);
    return it == ps.end() ? nullptr : &it->second;
}

// Element i of a numeric parameter as a number.
double number(const Bytes& b, const Parameter& p, std::size_t i) {
    const std::size_t at = p.data_at + i * p.element_bytes();
    switch (p.type) {
        case 1: return b.u8(at);
        case 2: return b.i16(at);
        case 4: return b.f32(at);
        default: return std::nan("");
    }
}

std::optional<double> first_number(const Bytes& b, const Parameters& ps, const char* key) {
    const Parameter* p = find(ps, key);
    if (!p || p->type == -1 || p->element_count == 0) return std::nullopt;
    return number(b, *p, 0);
}

// A character parameter as strings: dims [length, count...], or one string for one dim.
std::vector<std::string> strings(const Bytes& b, const Parameter& p) {
    std::vector<std::string> out;
    if (p.type != -1 || p.dims.empty()) return out;
    const std::size_t len = p.dims[0];
    if (len == 0) return out;
    const std::size_t count = p.element_count / len;
    for (std::size_t i = 0; i < count; ++i) out.push_back(trimmed(b.text(p.data_at + i * len, len)));
    return out;
}

// A frame number stored as two 16-bit words (TRIAL:ACTUAL_START_FIELD, _END_FIELD).
std::optional<std::uint32_t> field_frame(const Bytes& b, const Parameters& ps, const char* key) {
    const Parameter* p = find(ps, key);
    if (!p || p->type != 2 || p->element_count < 2) return std::nullopt;
    return static_cast<std::uint32_t>(b.u16(p->data_at)) + kWordRange * b.u16(p->data_at + 2);
}

std::vector<std::string> point_labels(const Bytes& b, const Parameters& ps, std::size_t points) {
    std::vector<std::string> labels;
    // LABELS holds at most 255 names; writers continue in LABELS2, LABELS3...
    for (int k = 1; labels.size() < points; ++k) {
        const std::string key = k == 1 ? "POINT:LABELS" : "POINT:LABELS" + std::to_string(k);
        const Parameter* p = find(ps, key.c_str());
        if (!p) break;
        for (auto& s : strings(b, *p)) labels.push_back(std::move(s));
    }
    labels.resize(std::min(labels.size(), points));
    for (std::size_t i = 0; i < points; ++i) {
        if (i < labels.size() && !labels[i].empty()) continue;
        char buf[32];
        std::snprintf(buf, sizeof buf, "point_%02zu", i + 1);
        if (i < labels.size()) labels[i] = buf; else labels.emplace_back(buf);
    }
    return labels;
}

}  // namespace

bool looks_like_c3d(std::string_view head) {
    return head.size() >= 2 && static_cast<std::uint8_t>(head[1]) == kHeaderKey && static_cast<std::uint8_t>(head[0]) >= 2;
}

C3dDocument parse_c3d(std::string_view bytes, const std::string& name) {
    Bytes b(bytes, name);
    if (bytes.size() < kBlockBytes)
        throw ParseError(name, "truncated C3D header: the file has " + std::to_string(bytes.size()) +
                                   " bytes, the header block alone is 512");
    if (b.u8(1) != kHeaderKey)
        throw ParseError(name, "not a C3D file: byte 2 is " + hex_byte(b.u8(1)) + ", expected the key 0x50");
    const std::size_t param_block = b.u8(0);
    if (param_block < 2)
        throw ParseError(name, "the header points to parameter block " + std::to_string(param_block) +
                                   "; it must follow the header block (2 or later)");
    const std::size_t param_at = (param_block - 1) * kBlockBytes;
    b.need(param_at, kParameterPreambleBytes, "the parameter section at block " + std::to_string(param_block));
    const unsigned processor = b.u8(param_at + 3);
    if (processor != 84 && processor != 85 && processor != 86)
        throw ParseError(name, "unknown processor type " + std::to_string(processor) +
                                   " in the parameter section (expected 84 Intel, 85 DEC or 86 MIPS)");
    C3dDocument doc;
    doc.processor = static_cast<C3dProcessor>(processor);
    b.set_processor(doc.processor);

    const std::size_t points = b.u16(2);
    doc.analog_values_per_frame = b.u16(4);
    std::uint32_t first = b.u16(6), last = b.u16(8);
    const float scale = b.f32(12);
    const std::size_t data_block = b.u16(16);
    const float header_rate = b.f32(20);

    const Parameters ps = read_parameters(b, param_at);
    // The header's 16-bit frame numbers saturate on long takes; TRIAL has the full ones.
    if (const auto s = field_frame(b, ps, "TRIAL:ACTUAL_START_FIELD"), e = field_frame(b, ps, "TRIAL:ACTUAL_END_FIELD");
        s && e && last == kWordRange - 1 && *e > last && *s == first)
        last = *e;
    if (points == 0) throw ParseError(name, "the header declares no 3D points");
    if (last < first)
        throw ParseError(name, "the header's last frame " + std::to_string(last) + " comes before its first frame " +
                                   std::to_string(first));
    if (!std::isfinite(scale) || scale == 0.0f)
        throw ParseError(name, "the header's scale factor is 0 or not a number (positive: integer data, "
                               "negative: floating-point data)");
    if (data_block < 2)
        throw ParseError(name, "the header points to data block " + std::to_string(data_block) +
                                   "; it must follow the header block (2 or later)");
    doc.float_storage = scale < 0.0f;
    doc.scale = std::abs(static_cast<double>(scale));
    doc.first_frame = first;

    const std::size_t value_bytes = doc.float_storage ? 4 : 2;
    const std::size_t frame_bytes = (points * kWordsPerPoint + doc.analog_values_per_frame) * value_bytes;
    const std::size_t frames = static_cast<std::size_t>(last - first) + 1;
    const std::size_t data_at = (data_block - 1) * kBlockBytes;
    const std::size_t room = data_at < bytes.size() ? (bytes.size() - data_at) / frame_bytes : 0;
    if (frames > room)
        throw ParseError(name, "the header declares " + std::to_string(frames) + " frames (" + std::to_string(first) +
                                   "-" + std::to_string(last) + ") of " + std::to_string(frame_bytes) +
                                   " bytes from block " + std::to_string(data_block) + ", but the file holds " +
                                   std::to_string(room));

    const auto rate = first_number(b, ps, "POINT:RATE");
    doc.rate_hz = rate && std::isfinite(*rate) && *rate > 0.0 ? *rate : static_cast<double>(header_rate);
    if (!std::isfinite(doc.rate_hz) || !(doc.rate_hz > 0.0))
        throw ParseError(name, "no frame rate: POINT:RATE and the header's rate are both missing or not positive");
    if (const Parameter* u = find(ps, "POINT:UNITS")) {
        const auto s = strings(b, *u);
        if (!s.empty()) doc.units = s.front();
    }
    doc.labels = point_labels(b, ps, points);

    const auto nf = static_cast<Eigen::Index>(frames), np = static_cast<Eigen::Index>(points);
    doc.positions = Eigen::MatrixXd::Zero(nf, 3 * np);
    doc.valid.resize(nf, np);
    for (Eigen::Index f = 0; f < nf; ++f) {
        const std::size_t base = data_at + static_cast<std::size_t>(f) * frame_bytes;
        for (Eigen::Index p = 0; p < np; ++p) {
            const std::size_t at = base + static_cast<std::size_t>(p) * kWordsPerPoint * value_bytes;
            double xyz[3];
            double residual = 0.0;
            if (doc.float_storage) {
                for (int k = 0; k < 3; ++k) xyz[k] = b.f32(at + 4 * static_cast<std::size_t>(k));
                residual = b.f32(at + 12);
            } else {
                for (int k = 0; k < 3; ++k) xyz[k] = b.i16(at + 2 * static_cast<std::size_t>(k)) * doc.scale;
                residual = b.i16(at + 6);
            }
            const bool ok = residual >= 0.0 && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
            doc.valid(f, p) = ok;
            if (ok)
                for (int k = 0; k < 3; ++k) doc.positions(f, 3 * p + k) = xyz[k];
        }
    }
    return doc;
}

Motion c3d_motion(C3dDocument doc, std::vector<std::size_t>& gap_frames) {
    Motion m;
    m.fps = doc.rate_hz;
    m.joint_names = doc.labels;
    m.positions = std::move(doc.positions);
    // C3D systems put Z up by convention; resolve_body_map measures it from the body anyway.
    m.up_axis = Axis::Z;
    const std::string u = upper(doc.units);
    m.units = u == "MM" ? "mm" : u == "CM" ? "cm" : u == "M" ? "m" : "unknown";

    const Eigen::Index nf = doc.valid.rows();
    gap_frames.assign(doc.point_count(), 0);
    for (Eigen::Index p = 0; p < doc.valid.cols(); ++p) {
        auto col = m.positions.middleCols(3 * p, 3);
        Eigen::Index prev = -1;  // last valid frame seen
        for (Eigen::Index f = 0; f <= nf; ++f) {
            if (f < nf && !doc.valid(f, p)) continue;
            // Frames prev+1 .. f-1 are a gap between valid frames prev and f (either may be absent).
            for (Eigen::Index g = prev + 1; g < f; ++g) {
                if (prev >= 0 && f < nf) {
                    const double t = static_cast<double>(g - prev) / static_cast<double>(f - prev);
                    col.row(g) = (1.0 - t) * col.row(prev) + t * col.row(f);
                } else if (prev >= 0) {
                    col.row(g) = col.row(prev);
                } else if (f < nf) {
                    col.row(g) = col.row(f);
                }
            }
            gap_frames[static_cast<std::size_t>(p)] += static_cast<std::size_t>(f - prev - 1);
            prev = f;
        }
    }
    return m;
}

}  // namespace choreoseg::motion

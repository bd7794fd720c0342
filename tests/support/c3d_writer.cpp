// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/c3d_writer.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace choreoseg::test {

namespace {

constexpr std::size_t kBlock = 512;

class Out {
public:
    explicit Out(int processor) : processor_(processor) {}
    std::string bytes;

    void u8(unsigned v) { bytes.push_back(static_cast<char>(v & 0xffu)); }
    void i16(int v) {
        const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
        if (processor_ == 86) {
            u8(u >> 8);
            u8(u);
        } else {
            u8(u);
            u8(u >> 8);
        }
    }
    void f32(float v) {
        if (processor_ == 85) {
            // DEC (VAX F): the IEEE bits of 4v with their two 16-bit words swapped.
            const auto b = std::bit_cast<std::uint32_t>(v * 4.0f);
            u8(b >> 16);
            u8(b >> 24);
            u8(b);
            u8(b >> 8);
            return;
        }
        const auto b = std::bit_cast<std::uint32_t>(v);
        if (processor_ == 86) {
            u8(b >> 24); u8(b >> 16); u8(b >> 8); u8(b);
        } else {
            u8(b); u8(b >> 8); u8(b >> 16); u8(b >> 24);
        }
    }
    void text(const std::string& s) { bytes += s; }
    void pad_to_block() { bytes.resize((bytes.size() + kBlock - 1) / kBlock * kBlock, '\0'); }

private:
    int processor_;
};

// One parameter record's bytes after its offset word.
struct Record {
    std::string name;
    int group;  // negative: a group's id; positive: the group a parameter belongs to
    std::string body;
};

std::string parameter_section(const C3dSpec& s, std::size_t data_block) {
    const int proc = s.processor;
    std::vector<Record> recs;
    recs.push_back({"POINT", -1, std::string(1, '\0')});  // no description
    auto param = [&](const std::string& name, auto&& fill) {
        Out o(proc);
        fill(o);
        o.u8(0);  // no description
        recs.push_back({name, 1, o.bytes});
    };
    param("USED", [&](Out& o) { o.u8(2); o.u8(0); o.i16(static_cast<int>(s.labels.size())); });
    param("SCALE", [&](Out& o) { o.u8(4); o.u8(0); o.f32(s.float_storage ? -s.scale : s.scale); });
    param("RATE", [&](Out& o) { o.u8(4); o.u8(0); o.f32(s.rate_hz); });
    param("DATA_START", [&](Out& o) { o.u8(2); o.u8(0); o.i16(static_cast<int>(data_block)); });
    param("UNITS", [&](Out& o) {
        o.u8(0xff); o.u8(1); o.u8(static_cast<unsigned>(s.units.size())); o.text(s.units);
    });
    std::size_t width = 1;
    for (const auto& l : s.labels) width = std::max(width, l.size());
    param("LABELS", [&](Out& o) {
        o.u8(0xff); o.u8(2); o.u8(static_cast<unsigned>(width)); o.u8(static_cast<unsigned>(s.labels.size()));
        for (const auto& l : s.labels) o.text(l + std::string(width - l.size(), ' '));
    });

    Out o(proc);
    o.u8(1); o.u8(0x50); o.u8(0); o.u8(static_cast<unsigned>(proc));  // block count patched below
    for (std::size_t i = 0; i < recs.size(); ++i) {
        const Record& r = recs[i];
        o.u8(static_cast<unsigned>(r.name.size()));
        o.u8(static_cast<unsigned>(static_cast<std::uint8_t>(static_cast<std::int8_t>(r.group))));
        o.text(r.name);
        o.i16(i + 1 == recs.size() ? 0 : static_cast<int>(2 + r.body.size()));
        o.text(r.body);
    }
    o.u8(0); o.u8(0);  // end of the section
    o.pad_to_block();
    o.bytes[2] = static_cast<char>(o.bytes.size() / kBlock);
    return o.bytes;
}

}  // namespace

std::string c3d_bytes(const C3dSpec& s) {
    const std::size_t points = s.labels.size();
    // Sized first so DATA_START can be written: the section's length does not depend on it.
    const std::size_t param_blocks = parameter_section(s, 0).size() / kBlock;
    const std::size_t data_block = 2 + param_blocks;

    Out h(s.processor);
    h.u8(2); h.u8(0x50);
    h.i16(static_cast<int>(points));
    h.i16(static_cast<int>(s.analog_values_per_frame));
    h.i16(s.first_frame);
    h.i16(s.first_frame + static_cast<int>(s.frames.size()) - 1);
    h.i16(0);  // max interpolation gap
    h.f32(s.float_storage ? -s.scale : s.scale);
    h.i16(static_cast<int>(data_block));
    h.i16(static_cast<int>(s.analog_values_per_frame));  // one analog channel
    h.f32(s.rate_hz);
    h.pad_to_block();

    Out d(s.processor);
    for (std::size_t f = 0; f < s.frames.size(); ++f) {
        for (std::size_t p = 0; p < points; ++p) {
            const bool gap = s.gaps.count({f, p}) > 0;
            const auto& xyz = s.frames[f][p];
            for (int k = 0; k < 3; ++k) {
                const double v = gap ? 0.0 : xyz[static_cast<std::size_t>(k)];
                if (s.float_storage) d.f32(static_cast<float>(v));
                else d.i16(static_cast<int>(std::lround(v / s.scale)));
            }
            if (s.float_storage) d.f32(gap ? -1.0f : 0.0f);
            else d.i16(gap ? -1 : 0);
        }
        for (std::size_t a = 0; a < s.analog_values_per_frame; ++a) {
            // A ramp that would read as a large coordinate if it were not skipped.
            if (s.float_storage) d.f32(1000.0f + static_cast<float>(a));
            else d.i16(1000 + static_cast<int>(a));
        }
    }
    d.pad_to_block();
    return h.bytes + parameter_section(s, data_block) + d.bytes;
}

}  // namespace choreoseg::test

namespace choreoseg::test {

C3dSpec vicon_marker_take(std::size_t frames) {
    const std::vector<std::pair<std::string, std::array<double, 3>>> body = {
        {"LSHO", {-200, 0, 1450}}, {"RSHO", {200, 0, 1450}},  {"LELB", {-250, 0, 1150}}, {"RELB", {250, 0, 1150}},
        {"LWRA", {-250, 0, 850}},  {"RWRA", {250, 0, 850}},   {"LFWT", {-120, 50, 1000}}, {"RFWT", {120, 50, 1000}},
        {"T10", {0, -100, 1250}},  {"LKNE", {-110, 20, 520}}, {"RKNE", {110, 20, 520}},   {"LANK", {-100, 0, 80}},
        {"RANK", {100, 0, 80}},    {"LHEE", {-100, -60, 40}}, {"RHEE", {100, -60, 40}},   {"LTOE", {-100, 130, 30}},
        {"RTOE", {100, 130, 30}},  {"LFHD", {-60, 60, 1700}}};
    C3dSpec s;
    s.float_storage = true;
    s.scale = 0.1f;
    s.rate_hz = 80.0f;
    for (const auto& [name, xyz] : body) s.labels.push_back("vsk:" + name);
    constexpr double kSwingRad = 40.0 * 3.14159265358979323846 / 180.0;
    constexpr double kForearmMm = 300.0;
    for (std::size_t f = 0; f < frames; ++f) {
        std::vector<std::array<double, 3>> row;
        for (const auto& [name, xyz] : body) row.push_back(xyz);
        const double a = kSwingRad * std::sin(2.0 * 3.14159265358979323846 * static_cast<double>(f) / 80.0);
        row[5] = {250.0, kForearmMm * std::sin(a), 1150.0 - kForearmMm * std::cos(a)};
        s.frames.push_back(row);
    }
    return s;
}

}  // namespace choreoseg::test

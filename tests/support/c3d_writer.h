// SPDX-License-Identifier: GPL-3.0-or-later
// A minimal C3D writer for tests: the header block, a POINT group and the point data, in any
// of the three processor formats, integer or float storage, with gaps and analog samples.
#pragma once

#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace choreoseg::test {

struct C3dSpec {
    int processor = 84;            // 84 Intel, 85 DEC, 86 MIPS
    bool float_storage = false;    // header scale written negative
    float scale = 0.25f;           // integer storage: position = int16 * scale
    float rate_hz = 100.0f;
    std::string units = "mm";
    std::vector<std::string> labels;
    int first_frame = 1;
    std::size_t analog_values_per_frame = 0;  // written after each frame's points (a ramp)
    // frames[f][p] = x, y, z of point p in frame f, in `units`
    std::vector<std::vector<std::array<double, 3>>> frames;
    std::set<std::pair<std::size_t, std::size_t>> gaps;  // (frame, point) written as missing
};

// The file's bytes.
std::string c3d_bytes(const C3dSpec& spec);

}  // namespace choreoseg::test

namespace choreoseg::test {

// A standing Vicon-labelled marker body ("vsk:LSHO", ...), Z up, millimetres, 80 Hz, whose
// right forearm swings by +-40 degrees at 1 Hz; `frames` frames, float storage.
C3dSpec vicon_marker_take(std::size_t frames);

}  // namespace choreoseg::test

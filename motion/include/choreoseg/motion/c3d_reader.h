// SPDX-License-Identifier: GPL-3.0-or-later
// Binary C3D motion capture files (C3D.org, "The C3D File Format User Guide"): the 512-byte
// header, the parameter section's groups and parameters, and the 3D point data; analog
// samples are skipped. Intel (84), DEC (85) and MIPS (86) processor types; integer
// (scale > 0) and floating-point (scale < 0) storage.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

enum class C3dProcessor { Intel = 84, Dec = 85, Mips = 86 };

struct C3dDocument {
    C3dProcessor processor = C3dProcessor::Intel;
    std::vector<std::string> labels;  // POINT:LABELS (+LABELS2...), one per point, as written
    double rate_hz = 0.0;             // POINT:RATE, else the header's frame rate
    std::string units;                // POINT:UNITS as written ("mm"), empty when absent
    std::size_t first_frame = 1;      // the take's number for row 0 (header word 4)
    bool float_storage = false;       // scale factor < 0
    double scale = 1.0;               // header scale factor: int16 * scale = position
    std::size_t analog_values_per_frame = 0;  // header word 3, skipped after each frame's points
    // frames x (3 * points), in `units`; 0 where the point is missing.
    Eigen::MatrixXd positions;
    // frames x points: false where the file has no position (a negative residual word, or a
    // coordinate that is not a finite number).
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> valid;

    std::size_t frame_count() const { return static_cast<std::size_t>(positions.rows()); }
    std::size_t point_count() const { return labels.size(); }
};

// Parses a whole C3D file. Every offset and count is checked against the file's size before
// it is used; throws ParseError "NAME: problem" (one line) for a file it cannot read.
C3dDocument parse_c3d(std::string_view bytes, const std::string& name_for_errors);

// Every frame and point of `doc` as a Motion (joint names are the labels). A missing
// position is filled by linear interpolation between that point's nearest valid frames,
// held constant before its first and after its last, 0 for a point never seen;
// gap_frames[j] counts the frames filled for point j. Takes `doc` by value so a caller done
// with it can move its positions in instead of copying them.
Motion c3d_motion(C3dDocument doc, std::vector<std::size_t>& gap_frames);

// True when `head` (the file's first bytes) looks like a C3D header: the 0x50 key in byte 2
// and a parameter block number of at least 2.
bool looks_like_c3d(std::string_view head);

}  // namespace choreoseg::motion

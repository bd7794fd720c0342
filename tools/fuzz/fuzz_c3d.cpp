// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the C3D reader and its gap filling on what it accepts.
#include <cstdint>
#include <string>
#include <string_view>

#include "choreoseg/motion/c3d_reader.h"
#include "choreoseg/motion/parse_error.h"
#include "fuzz_check.h"

namespace mo = choreoseg::motion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name = "fuzz.c3d";
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const mo::C3dDocument doc = mo::parse_c3d(bytes, name);
        FUZZ_CHECK(doc.point_count() > 0);
        FUZZ_CHECK(doc.rate_hz > 0.0);
        FUZZ_CHECK(static_cast<std::size_t>(doc.positions.cols()) == 3 * doc.point_count());
        FUZZ_CHECK(doc.valid.rows() == doc.positions.rows());
        FUZZ_CHECK(static_cast<std::size_t>(doc.valid.cols()) == doc.point_count());
        // The points it read all came from the file: 8 bytes per point and frame at least.
        FUZZ_CHECK(doc.frame_count() * doc.point_count() * 8 <= size);
        std::vector<std::size_t> gaps;
        const mo::Motion m = mo::c3d_motion(doc, gaps);
        FUZZ_CHECK(m.positions.allFinite());
        FUZZ_CHECK(gaps.size() == doc.point_count());
        for (std::size_t g : gaps) FUZZ_CHECK(g <= doc.frame_count());
    } catch (const mo::ParseError& e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind(name, 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
    return 0;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the BVH reader and forward kinematics on what it accepts.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "fuzz_check.h"

namespace mo = choreoseg::motion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name = "fuzz.bvh";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const mo::BvhDocument doc = mo::parse_bvh(text, name);
        FUZZ_CHECK(!doc.joints.empty());
        FUZZ_CHECK(std::isfinite(doc.frame_time_s) && doc.frame_time_s > 0.0);
        FUZZ_CHECK(static_cast<std::size_t>(doc.frames.cols()) == doc.channel_count());
        FUZZ_CHECK(doc.frames.allFinite());
        for (std::size_t j = 0; j < doc.joints.size(); ++j)
            FUZZ_CHECK(doc.joints[j].parent < static_cast<int>(j));  // parents come first
        (void)mo::forward_kinematics(doc);
    } catch (const mo::ParseError& e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind(name, 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
    return 0;
}

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/plausibility.h"

#include <gtest/gtest.h>

#include "procedural_dancer.h"

using namespace choreoseg::motion;
using choreoseg::test::build_dancer;
using choreoseg::test::DancerScript;

namespace {
DancerScript stepping() {
    DancerScript s;
    s.fps = 10;
    s.duration_s = 20;
    for (double t = 0.5; t < 19.5; t += 1.0) s.left_touchdowns_s.push_back(t);
    for (double t = 1.0; t < 19.5; t += 1.0) s.right_touchdowns_s.push_back(t);
    s.swing_s = 0.6;
    return s;
}
}  // namespace

TEST(Plausibility, TrueFrameRateRaisesNoWarning) {
    const Motion m = build_dancer(stepping());
    const BodyMap map = resolve_body_map(m);
    EXPECT_GT(resting_foot_fraction(compute_features(m, map), map), kMinRestingFootFraction);
    EXPECT_TRUE(plausibility_warnings(compute_features(m, map), map).empty());
}

// The Dance-with-Melody waltz case: the file claims a higher rate than it was sampled at,
// so every speed is too high and the feet never seem to rest.
TEST(Plausibility, OverstatedFrameRateIsFlagged) {
    Motion m = build_dancer(stepping());
    m.fps = 60.0;
    const BodyMap map = resolve_body_map(m);
    const auto w = plausibility_warnings(compute_features(m, map), map);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("frame rate (60 fps) may be wrong"), std::string::npos) << w[0];
}

TEST(Plausibility, UnknownUnitsAreMentioned) {
    DancerScript s = stepping();
    s.scale = 0.2;  // a 32-unit body: no usual unit
    const Motion m = build_dancer(s);
    const BodyMap map = resolve_body_map(m);
    EXPECT_EQ(map.units, "unknown");
    const auto w = plausibility_warnings(compute_features(m, map), map);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("matches no usual unit"), std::string::npos);
}

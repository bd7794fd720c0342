// SPDX-License-Identifier: GPL-3.0-or-later
// read_take: the generated sample loaded, mapped and described as every command sees it.
#include <gtest/gtest.h>

#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "generated_take.h"

namespace choreoseg::pipeline {
namespace {

using test::generated_take;

TEST(ReadTake, DescribesTheTakeAndFindsItsFeatures) {
    MocapSource s;
    s.path = generated_take().bvh;
    const auto t = read_take(s);
    EXPECT_EQ(t.description.path, s.path);
    EXPECT_EQ(t.description.format, "bvh");
    EXPECT_EQ(t.description.fps_source, "file");
    EXPECT_NEAR(t.description.fps, generated_take().options.fps, 1e-6);  // BVH Frame Time in text
    EXPECT_EQ(t.description.frames, t.take.motion.frame_count());
    EXPECT_EQ(static_cast<std::size_t>(t.features.theta_dif_deg.size()), t.take.motion.frame_count());
}

TEST(ReadTake, AFrameRateOverrideIsRecordedAsSuch) {
    MocapSource s;
    s.path = generated_take().bvh;
    s.fps = 30.0;
    const auto t = read_take(s);
    EXPECT_EQ(t.description.fps_source, "--fps");
    EXPECT_DOUBLE_EQ(t.description.fps, 30.0);
}

TEST(ReadTake, AFileThatIsNoTakeIsAnInputErrorNamingIt) {
    MocapSource s;
    s.path = generated_take().wav;
    try {
        read_take(s);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(s.path + ":", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace choreoseg::pipeline

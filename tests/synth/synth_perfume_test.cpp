// SPDX-License-Identifier: GPL-3.0-or-later
// On the paper's own dancers (../shared/data/perfume; skipped when absent): the three takes
// segmented on their hand-built grid (--bpm 130 --first-beat 0.42), composed for 110 BPM.
#include <gtest/gtest.h>

#include "choreoseg/motion/bvh_reader.h"
#include "synth_fixture.h"

namespace choreoseg::test {
namespace {

TEST(SynthPerfume, MatchJoinsSmoothlyAndBeatsRandomOnJoinCostAndBeatAlignment) {
    CHOREOSEG_REQUIRE_SHARED_DATA(perfume, "perfume");
    TempDir tmp;
    const auto lib = tmp / "lib";
    std::filesystem::create_directories(lib);
    for (const char* take : {"aachan", "kashiyuka", "nocchi"}) {
        const auto bvh = lib / (std::string(take) + ".bvh");
        std::filesystem::copy_file(perfume / (std::string(take) + ".bvh"), bvh);
        // The rule-based decision: the learned one cuts Perfume about half as often as its
        // experts did (docs/segmentation-accuracy.md), too few primitives for smooth joins.
        const auto r = run_cli({"segment", bvh.string(), "--bpm", "130", "--first-beat", "0.42",
                                "--no-learned-decision", "-o",
                                (lib / (std::string(take) + ".json")).string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const std::vector<std::string> target{"--bpm", "110", "--beats", "64", "--first-beat", "0.5"};
    auto args = target;
    const auto match = run_synth(lib, tmp / "match.bvh", args);
    ASSERT_EQ(match.cli.exit_code, 0) << match.cli.err;
    const auto doc = motion::read_bvh((tmp / "match.bvh").string());
    EXPECT_EQ(doc.joints.size(), 23u);
    EXPECT_NEAR(doc.frame_time_s, 0.025, 1e-9);
    // 0.5 s + 64 beats at 110 BPM, from audio time 0, at 40 fps.
    EXPECT_EQ(doc.frames.rows(), std::lround((0.5 + 64 * 60.0 / 110.0) * 40.0) + 1);
    const auto& q = match.plan["quality"];
    EXPECT_LE(q["max_join_step_ratio"].get<double>(), 3.0);
    EXPECT_LE(q["max_join_jump_ratio"].get<double>(), q["max_join_step_ratio"].get<double>());
    EXPECT_EQ(match.plan["library"]["dances"].size(), 3u);

    double cost = 0.0, align = 0.0;
    for (int seed = 1; seed <= 3; ++seed) {
        args = target;
        args.insert(args.end(), {"--order", "random", "--seed", std::to_string(seed)});
        const auto r = run_synth(lib, tmp / ("random" + std::to_string(seed) + ".bvh"), args);
        ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
        cost += r.plan["quality"]["mean_join_cost_h"].get<double>() / 3.0;
        align += r.plan["quality"]["beat_alignment"].get<double>() / 3.0;
    }
    EXPECT_LT(q["mean_join_cost_h"].get<double>(), cost);
    EXPECT_GT(q["beat_alignment"].get<double>(), align);
}

}  // namespace
}  // namespace choreoseg::test

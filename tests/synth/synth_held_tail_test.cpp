// SPDX-License-Identifier: GPL-3.0-or-later
// A slot no primitive length fills at the end of the song is still danced (the dancer
// holds): the dance lasts to the song's last beat, not to the last piece.
#include <gtest/gtest.h>

#include <cmath>

#include "choreoseg/motion/bvh_reader.h"
#include "synth_fixture.h"

using namespace choreoseg::test;

TEST(SynthHeldTail, TheDanceLastsToTheLastBeatThroughAHeldTail) {
    SampleLibrary lib;
    const auto bvh = lib.tmp().path() / "tail.bvh";
    // 64 beats of 8-counts and a one-beat tail: no primitive is one beat long.
    const auto r = run_synth(lib.dir(), bvh, {"--bpm", "100", "--beats", "65", "--first-beat", "0.6"});
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
    bool tail_held = false;
    for (const auto& s : r.plan["slots"]) tail_held = tail_held || (s["held"].get<bool>() && s["beats"] == 1);
    ASSERT_TRUE(tail_held) << r.plan["slots"].dump();
    const auto doc = choreoseg::motion::read_bvh(bvh.string());
    // Audio time 0 to the last beat: 0.6 s + 65 beats at 0.6 s = 39.6 s, at 60 fps.
    EXPECT_EQ(doc.frames.rows(), static_cast<Eigen::Index>(std::lround(39.6 * 60.0)) + 1);
}

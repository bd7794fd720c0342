// SPDX-License-Identifier: GPL-3.0-or-later
// The detectors on the project's own procedural sample (data/sample, made by choreoseg-gen):
// its truth.json lists every symmetric/asymmetric switch and every footfall by construction.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/load.h"
#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

struct Sample {
    LoadedMocap mocap;
    nlohmann::json truth;
    MotionCandidates found;
};

const Sample* sample() {
    static const std::optional<Sample> s = []() -> std::optional<Sample> {
        const auto dir = choreoseg::test::source_dir() / "data" / "sample";
        if (!std::filesystem::exists(dir / "dance.bvh") || !std::filesystem::exists(dir / "truth.json")) return std::nullopt;
        Sample out{load_mocap((dir / "dance.bvh").string()),
                   nlohmann::json::parse(choreoseg::test::read_file(dir / "truth.json")), {}};
        out.found = detect_candidates(out.mocap.motion, resolve_body_map(out.mocap.motion));
        return out;
    }();
    return s ? &*s : nullptr;
}

}  // namespace

// Every switch within 3 frames (0.05 s at 60 fps) of where the phrase changes.
TEST(GeneratedSample, SymmetryDetectorFindsEverySwitch) {
    const Sample* s = sample();
    if (!s) GTEST_SKIP() << "data/sample not generated (build/choreoseg-gen sample --out data/sample)";
    const double tolerance_frames = 3.0;
    std::vector<std::pair<long, bool>> want;  // frame, becomes_symmetric
    for (const auto& r : s->truth["asymmetric_runs"]) {
        want.emplace_back(r["first_frame"].get<long>(), false);
        want.emplace_back(r["last_frame"].get<long>() + 1, true);
    }
    ASSERT_EQ(s->found.symmetry.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(s->found.symmetry[i].becomes_symmetric, want[i].second) << i;
        EXPECT_NEAR(static_cast<double>(s->found.symmetry[i].frame), static_cast<double>(want[i].first), tolerance_frames)
            << "switch " << i;
    }
}

// A detected touch-down is the frame the foot is about to land: within 3 frames (0.05 s).
TEST(GeneratedSample, FootstepDetectorFindsEveryFootfall) {
    const Sample* s = sample();
    if (!s) GTEST_SKIP() << "data/sample not generated";
    for (const auto& [name, side] : {std::pair{"LeftFoot", Side::Left}, std::pair{"RightFoot", Side::Right}}) {
        std::vector<long> found;
        for (const auto& f : s->found.footsteps)
            if (f.foot == side) found.push_back(static_cast<long>(f.frame));
        const auto& truth = s->truth["footfalls"][name];
        ASSERT_EQ(found.size(), truth.size()) << name;
        for (std::size_t i = 0; i < found.size(); ++i)
            EXPECT_NEAR(static_cast<double>(found[i]), truth[i]["frame"].get<double>(), 3.0) << name << " step " << i;
    }
}

TEST(GeneratedSample, ContactsCoverTheTrueContacts) {
    const Sample* s = sample();
    if (!s) GTEST_SKIP() << "data/sample not generated";
    for (const auto& [name, side] : {std::pair{"LeftFoot", Side::Left}, std::pair{"RightFoot", Side::Right}}) {
        std::vector<ContactInterval> found;
        for (const auto& c : s->found.contacts)
            if (c.foot == side) found.push_back(c);
        const auto& truth = s->truth["contacts"][name];
        ASSERT_EQ(found.size(), truth.size()) << name;
        for (std::size_t i = 0; i < found.size(); ++i) {
            EXPECT_NEAR(static_cast<double>(found[i].start_frame), truth[i]["first_frame"].get<double>(), 3.0) << name << i;
            EXPECT_NEAR(static_cast<double>(found[i].end_frame), truth[i]["last_frame"].get<double>(), 3.0) << name << i;
        }
    }
}

// The sample's dancer bounces on the beat (its pelvis dips on every beat), so its stops,
// the weight-effort minima, should fall on the music's beats (audio = mocap + offset).
TEST(GeneratedSample, MotionBeatsFallOnTheMusicBeats) {
    const Sample* s = sample();
    if (!s) GTEST_SKIP() << "data/sample not generated";
    const double offset = s->truth["offset_s"].get<double>();
    const auto beats = s->truth["beats"].get<std::vector<double>>();
    ASSERT_FALSE(s->found.motion_beats.empty());
    std::size_t on_beat = 0;
    for (const auto& b : s->found.motion_beats) {
        const double t = s->mocap.motion.time_s(b.frame) + offset;
        double nearest = 1e9;
        for (double beat : beats) nearest = std::min(nearest, std::abs(beat - t));
        on_beat += nearest < 0.1;
    }
    EXPECT_GE(static_cast<double>(on_beat), 0.9 * static_cast<double>(s->found.motion_beats.size()));
    EXPECT_GE(static_cast<double>(s->found.motion_beats.size()), 0.75 * static_cast<double>(beats.size()));
}

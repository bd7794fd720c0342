// SPDX-License-Identifier: GPL-3.0-or-later
// The procedural dance does what its truth says: feet plant, arms mirror, boundaries sit on beats.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bvh_fk.h"
#include "choreoseg/motion/bvh_writer.h"
#include "gen/choreography.h"
#include "gen/sample.h"

using namespace choreoseg::gen;
using choreoseg::gen::test::FkTake;
using nlohmann::json;

namespace {
struct Parsed {
    json truth;
    FkTake take;
    std::vector<std::vector<Eigen::Vector3d>> pos;  // frame x joint
};

Parsed build(const SampleOptions& o) {
    const Sample s = make_sample(o);
    std::ostringstream bvh;
    choreoseg::motion::write_bvh(s.dance.bvh, bvh);
    Parsed p{s.truth, choreoseg::gen::test::parse_bvh(bvh.str()), {}};
    for (std::size_t f = 0; f < p.take.frames.size(); ++f) p.pos.push_back(p.take.positions(f));
    return p;
}

const Parsed& default_sample() {
    static const Parsed p = build(SampleOptions{});
    return p;
}

// Beats that do not fall on frames (137 BPM at 50 fps), and a different offset.
const Parsed& unaligned_sample() {
    static const Parsed p = [] {
        SampleOptions o;
        o.bpm = 137.0;
        o.fps = 50.0;
        o.offset_s = 0.37;
        o.eight_counts = 4;
        o.seed = 11;
        return build(o);
    }();
    return p;
}

double elbow_angle_deg(const Parsed& p, std::size_t f, const std::string& side) {
    const auto& q = p.pos[f];
    const Eigen::Vector3d s = q[static_cast<std::size_t>(p.take.index(side + "Arm"))];
    const Eigen::Vector3d e = q[static_cast<std::size_t>(p.take.index(side + "ForeArm"))];
    const Eigen::Vector3d h = q[static_cast<std::size_t>(p.take.index(side + "Hand"))];
    return std::acos(std::clamp((s - e).normalized().dot((h - e).normalized()), -1.0, 1.0)) *
           180.0 / M_PI;
}

void check_truth_grid(const json& t) {
    const double bpm = t["generator"]["bpm"].get<double>();
    const double fps = t["mocap"]["fps"].get<double>();
    const double offset = t["offset_s"].get<double>();
    const auto beats = t["beats"].get<std::vector<double>>();
    const auto down = t["downbeats"].get<std::vector<double>>();
    const auto eight = t["eight_counts"].get<std::vector<double>>();
    ASSERT_GT(beats.size(), 16u);
    for (std::size_t i = 1; i < beats.size(); ++i)
        EXPECT_NEAR(beats[i] - beats[i - 1], 60.0 / bpm, 2e-6);
    ASSERT_EQ(t["meter"], 4);
    for (std::size_t i = 0; i < down.size(); ++i) EXPECT_DOUBLE_EQ(down[i], beats[4 * i]);
    for (std::size_t i = 0; i < eight.size(); ++i) EXPECT_DOUBLE_EQ(eight[i], beats[8 * i]);
    EXPECT_DOUBLE_EQ(t["first_beat_s"].get<double>(), beats[0]);
    EXPECT_GE(beats[0] - offset,
              0.5);  // the mocap starts with the dancer still, before the music's first beat

    std::size_t eight_seen = 0;
    for (const auto& b : t["boundaries"]) {
        const int k = b["beat"].get<int>();
        const double at = b["audio_time_s"].get<double>();
        EXPECT_DOUBLE_EQ(at, beats[static_cast<std::size_t>(k)]);  // on a beat, exactly
        EXPECT_NEAR(b["time_s"].get<double>(), at - offset, 1e-6);
        EXPECT_EQ(b["frame"].get<long>(), std::lround((at - offset) * fps));
        EXPECT_FALSE(b["sources"].empty());
        const auto src = b["sources"].get<std::vector<std::string>>();
        const bool is8 = std::find(src.begin(), src.end(), "eight_count") != src.end();
        EXPECT_EQ(is8, k % 8 == 0) << k;
        eight_seen += is8;
    }
    // Every 8-count start of the dance (including where it stops) is a boundary.
    EXPECT_EQ(eight_seen, eight.size());
    EXPECT_LT(t["boundaries"].back()["frame"].get<long>(), t["mocap"]["frames"].get<long>());
}
}  // namespace

TEST(Choreography, TilesEightCountsWithReasonedBoundariesForManySeeds) {
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const Choreography c = make_choreography({8, seed});
        EXPECT_NO_THROW(validate(c));
        EXPECT_EQ(c.total_beats, 64);
        int inner = 0, short_prims = 0;
        for (const Boundary& b : c.boundaries()) inner += b.beat % 8 != 0;
        for (const Primitive& p : c.primitives) {
            short_prims += p.beats == 2 || p.beats == 6;
            EXPECT_TRUE(p.beats == 2 || p.beats == 4 || p.beats == 6 || p.beats == 8);
        }
        EXPECT_GT(inner, 0) << "seed " << seed << ": every boundary is an 8-count";
        EXPECT_GT(short_prims, 0) << seed;
    }
}

TEST(Choreography, BoundaryReasonsMatchWhatChanges) {
    const Choreography c = make_choreography({8, 3});
    const auto bs = c.boundaries();
    for (std::size_t i = 1; i < c.primitives.size(); ++i) {
        const Primitive& a = c.primitives[i - 1];
        const Primitive& b = c.primitives[i];
        EXPECT_EQ(bs[i].beat, b.start_beat);
        EXPECT_EQ(bs[i].symmetry, is_symmetric(a.arms) != is_symmetric(b.arms));
        EXPECT_EQ(bs[i].footstep, a.step_interval != b.step_interval);
    }
}

TEST(Choreography, RejectsABoundaryWithoutReason) {
    Choreography c;
    c.primitives = {{0, 4, ArmPhrase::sym_raise, 1}, {4, 4, ArmPhrase::sym_pump, 1}};
    c.total_beats = 8;
    EXPECT_THROW(validate(c), std::logic_error);
    c.primitives = {{0, 6, ArmPhrase::sym_raise, 1}, {6, 4, ArmPhrase::left_raise, 1}};
    c.total_beats = 10;
    EXPECT_THROW(validate(c), std::logic_error);  // spans the 8-count start at beat 8
}

TEST(SampleTruth, GridAndBoundariesAreConsistent) { check_truth_grid(default_sample().truth); }

TEST(SampleTruth, OtherTemposAndFrameRatesKeepTheRules) {
    for (auto [bpm, fps] :
         {std::pair{90.0, 30.0}, std::pair{137.0, 120.0}, std::pair{100.0, 50.0}}) {
        SampleOptions o;
        o.bpm = bpm;
        o.fps = fps;
        o.eight_counts = 3;
        o.seed = 7;
        o.offset_s = 0.37;
        const Sample s = make_sample(o);
        SCOPED_TRACE(bpm);
        check_truth_grid(s.truth);
        EXPECT_EQ(s.truth["mocap"]["frames"].get<long>(), s.dance.bvh.frames.rows());
        EXPECT_NEAR(s.dance.bvh.frame_time_s, 1.0 / fps, 1e-12);
    }
}

TEST(Dancer, SkeletonIsAPlausibleHuman) {
    const Parsed& p = default_sample();
    const auto& q = p.pos[0];
    const double head = q[static_cast<std::size_t>(p.take.index("Head"))].y();
    EXPECT_GT(head, 140.0);  // head joint; the end site adds 18 cm: ~166 cm tall
    EXPECT_LT(head, 160.0);
    const double toe = q[static_cast<std::size_t>(p.take.index("LeftToeBase"))].y();
    EXPECT_NEAR(toe, 2.0, 0.05);
    const double span = (q[static_cast<std::size_t>(p.take.index("LeftArm"))] -
                         q[static_cast<std::size_t>(p.take.index("RightArm"))])
                            .norm();
    EXPECT_GT(span, 30.0);
    EXPECT_LT(span, 45.0);
    EXPECT_EQ(p.take.joints.size(), 21u);
    EXPECT_EQ(p.take.joints[0].channels.size(), 6u);
}

TEST(Dancer, FeetArePlantedDuringContactsAndLiftBetween) {
    for (const Parsed* pp : {&default_sample(), &unaligned_sample()}) {
        const Parsed& p = *pp;
        SCOPED_TRACE(p.truth["generator"]["command"].get<std::string>());
        const double fps = p.truth["mocap"]["fps"].get<double>();
        const double contact_y = p.truth["skeleton"]["ankle_contact_height_cm"].get<double>();
        for (const std::string foot : {"LeftFoot", "RightFoot"}) {
            const auto j = static_cast<std::size_t>(p.take.index(foot));
            std::size_t checked = 0;
            for (const auto& run : p.truth["contacts"][foot]) {
                const auto a = run["first_frame"].get<std::size_t>(),
                           b = run["last_frame"].get<std::size_t>();
                for (std::size_t f = a; f <= b; ++f) {
                    EXPECT_NEAR(p.pos[f][j].y(), contact_y, 0.02) << foot << " frame " << f;
                    if (f > a) {
                        const double speed = (p.pos[f][j] - p.pos[f - 1][j]).norm() * fps;
                        EXPECT_LT(speed, 0.5) << foot << " frame " << f;  // cm/s
                        ++checked;
                    }
                }
            }
            EXPECT_GT(checked, 500u);
            const auto& falls = p.truth["footfalls"][foot];
            ASSERT_GE(falls.size(), 8u);
            for (const auto& fall : falls) {
                const auto f = fall["frame"].get<std::size_t>();
                // Touch-down: at the floor on the footfall frame, lifted well clear a swing
                // earlier.
                EXPECT_NEAR(p.pos[f][j].y(), contact_y, 0.3) << foot << " " << f;
                const auto lift_frame =
                    static_cast<std::size_t>(std::ceil(fall["lift_time_s"].get<double>() * fps));
                double top = 0;
                for (std::size_t g = lift_frame; g < f; ++g) top = std::max(top, p.pos[g][j].y());
                EXPECT_GT(top, contact_y + 10.0) << foot << " " << f;
            }
        }
    }
}

TEST(Dancer, FootfallsFallOnBeatsAtTheirIntervals) {
    for (const Parsed* pp : {&default_sample(), &unaligned_sample()}) {
        const Parsed& p = *pp;
        SCOPED_TRACE(p.truth["generator"]["command"].get<std::string>());
        const auto beats = p.truth["beats"].get<std::vector<double>>();
        std::vector<int> fall_beats;
        for (const std::string foot : {"LeftFoot", "RightFoot"})
            for (const auto& fall : p.truth["footfalls"][foot]) {
                EXPECT_DOUBLE_EQ(fall["audio_time_s"].get<double>(),
                                 beats[fall["beat"].get<std::size_t>()]);
                fall_beats.push_back(fall["beat"].get<int>());
            }
        std::sort(fall_beats.begin(), fall_beats.end());
        // Within each stepping primitive footfalls are step_interval apart.
        for (const auto& prim : p.truth["primitives"]) {
            if (prim["step_interval_beats"].is_null()) continue;
            const int a = prim["start_beat"].get<int>(), n = prim["beats"].get<int>(),
                      k = prim["step_interval_beats"].get<int>();
            std::vector<int> in;
            for (int b : fall_beats)
                if (b > a && b <= a + n) in.push_back(b);
            ASSERT_EQ(static_cast<int>(in.size()), n / k) << a;
            for (std::size_t i = 0; i < in.size(); ++i)
                EXPECT_EQ(in[i], a + k * static_cast<int>(i + 1));
        }
    }
}

TEST(Dancer, ElbowsMatchInSymmetricRunsAndDifferInAsymmetricOnes) {
    for (const Parsed* pp : {&default_sample(), &unaligned_sample()}) {
        const Parsed& p = *pp;
        SCOPED_TRACE(p.truth["generator"]["command"].get<std::string>());
        const auto hips = static_cast<std::size_t>(p.take.index("Hips"));
        const auto lh = static_cast<std::size_t>(p.take.index("LeftHand"));
        const auto rh = static_cast<std::size_t>(p.take.index("RightHand"));
        for (const auto& run : p.truth["symmetric_runs"]) {
            for (std::size_t f = run["first_frame"].get<std::size_t>();
                 f <= run["last_frame"].get<std::size_t>(); ++f) {
                ASSERT_NEAR(elbow_angle_deg(p, f, "Left"), elbow_angle_deg(p, f, "Right"), 0.05)
                    << f;
                // Mirror images about the body's midline.
                const Eigen::Vector3d l = p.pos[f][lh] - p.pos[f][hips],
                                      r = p.pos[f][rh] - p.pos[f][hips];
                ASSERT_NEAR(l.x(), -r.x(), 0.01) << f;
                ASSERT_NEAR(l.y(), r.y(), 0.01) << f;
                ASSERT_NEAR(l.z(), r.z(), 0.01) << f;
            }
        }
        ASSERT_GE(p.truth["asymmetric_runs"].size(), 2u);
        for (const auto& run : p.truth["asymmetric_runs"]) {
            std::vector<double> diff;
            for (std::size_t f = run["first_frame"].get<std::size_t>();
                 f <= run["last_frame"].get<std::size_t>(); ++f)
                diff.push_back(
                    std::abs(elbow_angle_deg(p, f, "Left") - elbow_angle_deg(p, f, "Right")));
            std::nth_element(diff.begin(), diff.begin() + static_cast<long>(diff.size() / 2),
                             diff.end());
            EXPECT_GT(diff[diff.size() / 2], 10.0) << "run from frame " << run["first_frame"];
        }
        // The symmetric phrases really move the elbows (not just rest).
        double lo = 180, hi = 0;
        for (std::size_t f = 0; f < p.pos.size(); ++f) {
            lo = std::min(lo, elbow_angle_deg(p, f, "Left"));
            hi = std::max(hi, elbow_angle_deg(p, f, "Left"));
        }
        EXPECT_GT(hi - lo, 60.0);
    }
}

TEST(Dancer, MotionIsContinuous) {
    const Parsed& p = default_sample();
    const double fps = p.truth["mocap"]["fps"].get<double>();
    // No joint jumps between frames: hands move under ~6 m/s, as a dancer's do.
    for (std::size_t f = 1; f < p.pos.size(); ++f)
        for (std::size_t j = 0; j < p.pos[f].size(); ++j)
            ASSERT_LT((p.pos[f][j] - p.pos[f - 1][j]).norm() * fps, 600.0)
                << "frame " << f << " joint " << j;
}

TEST(Dancer, DeterministicForASeed) {
    SampleOptions o;
    o.eight_counts = 2;
    const Sample a = make_sample(o), b = make_sample(o);
    EXPECT_EQ(a.truth, b.truth);
    EXPECT_TRUE(a.dance.bvh.frames == b.dance.bvh.frames);
    EXPECT_EQ(a.song.samples, b.song.samples);
    o.seed = 2;
    EXPECT_NE(make_sample(o).truth["primitives"], a.truth["primitives"]);
}

TEST(Dancer, RejectsOptionsOutOfRange) {
    SampleOptions o;
    o.fps = 20;
    EXPECT_THROW(make_sample(o), std::invalid_argument);
    o = {};
    o.offset_s = 2.0;  // after the first beat
    EXPECT_THROW(make_sample(o), std::invalid_argument);
    o = {};
    o.bpm = 300;
    EXPECT_THROW(make_sample(o), std::invalid_argument);
}

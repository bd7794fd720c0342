// SPDX-License-Identifier: GPL-3.0-or-later
// Detectors on dancers built in the test: the switches and footfalls are known exactly.
#include "choreoseg/motion/detectors.h"

#include <gtest/gtest.h>

#include "choreoseg/core/beat_grid.h"
#include "procedural_dancer.h"

using namespace choreoseg::motion;
using choreoseg::test::build_dancer;
using choreoseg::test::DancerScript;

namespace {

// Right elbow bends to 90 deg during [2, 4) s, with a 0.05 s blip at 5 s the detector must
// not trust; the left elbow stays at 150 deg.
DancerScript switching_arms(double fps) {
    DancerScript s;
    s.fps = fps;
    s.duration_s = 7.0;
    s.right_elbow_deg = [](double t) {
        if (t >= 2.0 && t < 4.0) return 90.0;
        if (t >= 5.0 && t < 5.05) return 90.0;
        return 150.0;
    };
    return s;
}

long frame_at(double t, double fps) { return std::lround(t * fps); }

}  // namespace

TEST(SymmetryDetector, FindsEachSwitchAndIgnoresShortBlips) {
    for (double fps : {40.0, 120.0, 25.0}) {
        const Motion m = build_dancer(switching_arms(fps));
        const BodyMap map = resolve_body_map(m);
        const MotionCandidates c = detect_candidates(m, map);
        ASSERT_EQ(c.symmetry.size(), 2u) << fps << " fps";
        EXPECT_NEAR(static_cast<double>(c.symmetry[0].frame), frame_at(2.0, fps), 1.0) << fps;
        EXPECT_FALSE(c.symmetry[0].becomes_symmetric);
        EXPECT_NEAR(c.symmetry[0].theta_dif_deg, 60.0, 1e-6);
        EXPECT_NEAR(static_cast<double>(c.symmetry[1].frame), frame_at(4.0, fps), 1.0) << fps;
        EXPECT_TRUE(c.symmetry[1].becomes_symmetric);
        EXPECT_NEAR(c.symmetry[1].theta_dif_deg, 0.0, 1e-6);
    }
}

TEST(SymmetryDetector, GradualChangesSwitchWhereTheChangeBegins) {
    DancerScript s;
    s.fps = 40;
    s.duration_s = 6;
    // Ramps from 0 to 60 deg difference over [2, 3] s and back over [4, 5] s: the threshold
    // (20 deg) is crossed at 2.33 s and 4.67 s, but the change begins at 2 s and ends at 5 s.
    s.right_elbow_deg = [](double t) {
        return 150.0 - 60.0 * std::clamp(t - 2.0, 0.0, 1.0) + 60.0 * std::clamp(t - 4.0, 0.0, 1.0);
    };
    const Motion m = build_dancer(s);
    const BodyMap map = resolve_body_map(m);
    const MotionCandidates c = detect_candidates(m, map);
    ASSERT_EQ(c.symmetry.size(), 2u);
    EXPECT_NEAR(static_cast<double>(c.symmetry[0].frame), 40.0 * 2.0, 1.0);
    EXPECT_NEAR(static_cast<double>(c.symmetry[1].frame), 40.0 * 5.0, 1.0);
    // The paper's plain rule, without backtracking, reports the threshold crossings.
    DetectorParams plain;
    plain.symmetry.backtrack_max_s = 0.0;
    const MotionCandidates p = detect_candidates(m, map, plain);
    ASSERT_EQ(p.symmetry.size(), 2u);
    EXPECT_NEAR(static_cast<double>(p.symmetry[0].frame), 40.0 * (2.0 + 1.0 / 3.0), 1.0);
    EXPECT_NEAR(static_cast<double>(p.symmetry[1].frame), 40.0 * (5.0 - 1.0 / 3.0), 1.0);
}

TEST(SymmetryDetector, ShortRunsAreAbsorbedShortestFirst) {
    // 10 symmetric, 3 asymmetric (too short), 10 symmetric, 12 asymmetric.
    Eigen::VectorXd d(35);
    d << Eigen::VectorXd::Zero(10), Eigen::VectorXd::Constant(3, 50), Eigen::VectorXd::Zero(10),
        Eigen::VectorXd::Constant(12, 50);
    const SymmetryAnalysis a = detect_symmetry(d, 20.0, 7);
    ASSERT_EQ(a.runs.size(), 2u);
    EXPECT_TRUE(a.runs[0].symmetric);
    EXPECT_EQ(a.runs[0].end_frame, 22u);
    ASSERT_EQ(a.candidates.size(), 1u);
    EXPECT_EQ(a.candidates[0].frame, 23u);
    EXPECT_FALSE(a.candidates[0].becomes_symmetric);
    EXPECT_DOUBLE_EQ(a.candidates[0].theta_dif_deg, 50.0);
}

TEST(SymmetryDetector, BeatGridCanLengthenTheMinimumRun) {
    DancerScript s = switching_arms(40);
    s.right_elbow_deg = [](double t) { return (t >= 2.0 && t < 3.0) ? 90.0 : 150.0; };  // 1 s asymmetric
    const Motion m = build_dancer(s);
    const BodyMap map = resolve_body_map(m);
    EXPECT_EQ(detect_candidates(m, map).symmetry.size(), 2u);
    DetectorParams p;
    p.symmetry.min_run_beats = 4.0;  // 4 beats at 120 BPM = 2 s: the 1 s run is not trusted
    const auto grid = choreoseg::audio::make_manual_grid({120.0, 0.0, std::nullopt, 4, 7.0});
    EXPECT_EQ(detect_candidates(m, map, p, &grid).symmetry.size(), 0u);
    EXPECT_EQ(detect_candidates(m, map, p, nullptr).symmetry.size(), 2u);  // the grid is optional
}

TEST(FootstepDetector, FindsEveryTouchDownAtAnyRateAndScale) {
    for (double fps : {25.0, 40.0, 120.0}) {
        for (double scale : {1.0, 0.01, 1.0 / 2.54}) {
            DancerScript s;
            s.fps = fps;
            s.scale = scale;
            s.left_touchdowns_s = {1.0, 2.0, 3.0, 4.0, 5.0};
            s.right_touchdowns_s = {1.5, 2.5, 3.5, 4.5};
            const Motion m = build_dancer(s);
            const BodyMap map = resolve_body_map(m);
            const MotionCandidates c = detect_candidates(m, map);
            std::vector<std::pair<double, Side>> want;
            for (double t : s.left_touchdowns_s) want.emplace_back(t, Side::Left);
            for (double t : s.right_touchdowns_s) want.emplace_back(t, Side::Right);
            std::sort(want.begin(), want.end());
            ASSERT_EQ(c.footsteps.size(), want.size()) << fps << " fps, scale " << scale;
            for (std::size_t i = 0; i < want.size(); ++i) {
                EXPECT_EQ(c.footsteps[i].foot, want[i].second);
                // Touch-down within 2 frames at 25-40 fps, 0.05 s at 120 fps.
                EXPECT_NEAR(static_cast<double>(c.footsteps[i].frame), want[i].first * fps, std::max(2.0, 0.05 * fps))
                    << "step " << i << " at " << fps << " fps, scale " << scale;
            }
            // Each foot is planted from frame 0, then once after every touch-down.
            EXPECT_EQ(c.contacts.size(), want.size() + 2);
        }
    }
}

TEST(FootstepDetector, HysteresisKeepsOneContactThroughJitter) {
    FootTrack foot;
    const Eigen::Index n = 100;
    foot.speed = Eigen::VectorXd::Constant(n, 100.0);  // body height 100: enter < 15, release > 30
    foot.height = Eigen::VectorXd::Constant(n, 3.0);  // low (< 5), but above the floor rule (2)
    for (Eigen::Index i = 20; i < 80; ++i) foot.speed[i] = (i % 2) ? 10.0 : 25.0;  // jitter around 15
    foot.accel = Eigen::VectorXd::Zero(n);
    const auto c = detect_contacts(foot, Side::Left, 100.0, 100.0, FootstepParams{});
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].start_frame, 21u);
    EXPECT_EQ(c[0].end_frame, 79u);
}

TEST(FootstepDetector, LiftOffByAccelerationAndContactByHeight) {
    FootTrack foot;
    const Eigen::Index n = 100;
    foot.speed = Eigen::VectorXd::Constant(n, 5.0);
    foot.accel = Eigen::VectorXd::Zero(n);
    foot.height = Eigen::VectorXd::Constant(n, 3.0);
    // Frames 40..59: speeding up hard but still below the release speed -> lifted off.
    for (Eigen::Index i = 40; i < 60; ++i) {
        foot.speed[i] = 20.0;
        foot.accel[i] = 1000.0;
    }
    // Frames 70..89: fast, but on the floor -> in contact.
    for (Eigen::Index i = 70; i < 90; ++i) {
        foot.speed[i] = 500.0;
        foot.height[i] = 0.5;
    }
    const auto c = detect_contacts(foot, Side::Right, 100.0, 100.0, FootstepParams{});
    ASSERT_EQ(c.size(), 2u);
    // A slow foot high in the air (the top of a swing, a held leg lift) is not in contact.
    FootTrack raised = foot;
    raised.height.segment(20, 10).setConstant(20.0);
    EXPECT_EQ(detect_contacts(raised, Side::Right, 100.0, 100.0, FootstepParams{}).size(), 3u);
    EXPECT_EQ(c[0].start_frame, 0u);
    EXPECT_EQ(c[0].end_frame, 39u);
    EXPECT_EQ(c[1].start_frame, 60u);
    EXPECT_EQ(c[1].end_frame, 99u);
    EXPECT_EQ(c[1].foot, Side::Right);
}

TEST(MotionBeats, FindsTheStopsOfASwingingArm) {
    DancerScript s;
    s.fps = 60;
    s.duration_s = 5;
    // The forearm swings at 1 Hz; it stops at every extreme, every 0.5 s from 0.25 s.
    s.left_elbow_deg = [](double t) { return 120.0 + 40.0 * std::sin(2.0 * M_PI * t); };
    s.right_elbow_deg = s.left_elbow_deg;
    const Motion m = build_dancer(s);
    const MotionCandidates c = detect_candidates(m, resolve_body_map(m));
    std::vector<double> want;
    for (double t = 0.25; t < s.duration_s - 0.2; t += 0.5) want.push_back(t);
    ASSERT_EQ(c.motion_beats.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_NEAR(static_cast<double>(c.motion_beats[i].frame), want[i] * s.fps, 2.0) << i;
}

TEST(MotionBeats, FlatBottomGivesOneBeat) {
    Eigen::VectorXd we(40);
    for (Eigen::Index i = 0; i < 40; ++i) we[i] = std::abs(static_cast<double>(i) - 20.0);
    we.segment(18, 5).setZero();
    MotionBeatParams p;
    p.smoothing_s = 0.0;
    p.half_window_s = 0.05;  // 5 frames at 100 fps
    const auto beats = detect_motion_beats(we, 100.0, p);
    ASSERT_EQ(beats.size(), 1u);
    EXPECT_EQ(beats[0].frame, 18u);
}

// One arm pumps, then the other: between the two moves both elbows sit at the same angle for
// a moment. That coincidence of posture is not a symmetric run.
TEST(SymmetryDetector, AlternatingArmsStayAsymmetricThroughTheirCrossing) {
    DancerScript s;
    s.fps = 60;
    s.duration_s = 6;
    auto pump = [](double t, double start) {
        const double u = (t - start) / 0.7;
        return (u > 0 && u < 1) ? 160.0 - 80.0 * std::sin(M_PI * u) : 160.0;
    };
    s.left_elbow_deg = [&](double t) { return pump(t, 2.0); };
    s.right_elbow_deg = [&](double t) { return pump(t, 3.0); };  // 0.3 s after the left's move ends
    const Motion m = build_dancer(s);
    const MotionCandidates c = detect_candidates(m, resolve_body_map(m));
    ASSERT_EQ(c.symmetry.size(), 2u);
    EXPECT_FALSE(c.symmetry[0].becomes_symmetric);
    EXPECT_TRUE(c.symmetry[1].becomes_symmetric);
    // The change begins with the first pump (2.0 s) and ends with the second (3.7 s).
    EXPECT_NEAR(static_cast<double>(c.symmetry[0].frame), 2.0 * 60, 2.0);
    EXPECT_NEAR(static_cast<double>(c.symmetry[1].frame), 3.7 * 60, 2.0);
    // Without the agreement window the crossing splits the run in two (the paper's plain rule).
    DetectorParams plain;
    plain.symmetry.agreement_half_window_s = 0.0;
    EXPECT_EQ(detect_candidates(m, resolve_body_map(m), plain).symmetry.size(), 4u);
}

TEST(MotionBeats, AStillBodyHasNoBeats) {
    DancerScript s;
    s.fps = 60;
    s.duration_s = 4;
    const Motion m = build_dancer(s);  // nothing moves
    Motion noisy = m;
    noisy.positions += 0.01 * Eigen::MatrixXd::Random(m.positions.rows(), m.positions.cols());  // 0.1 mm jitter
    EXPECT_TRUE(detect_candidates(m, resolve_body_map(m)).motion_beats.empty());
    EXPECT_TRUE(detect_candidates(noisy, resolve_body_map(noisy)).motion_beats.empty());
}

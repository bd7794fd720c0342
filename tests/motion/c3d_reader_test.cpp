// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/c3d_reader.h"

#include <gtest/gtest.h>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/motion/parse_error.h"
#include "support/c3d_writer.h"
#include "support/test_support.h"

using namespace choreoseg::motion;
using choreoseg::test::C3dSpec;
using choreoseg::test::c3d_bytes;

namespace {

// Two points over three frames; every coordinate is a multiple of 0.25, so both integer
// storage (scale 0.25) and float storage hold it exactly.
C3dSpec two_points() {
    C3dSpec s;
    s.labels = {"subj:LELB", "RELB"};
    s.frames = {{{{1.0, 2.0, 3.0}}, {{-4.25, 5.5, 1700.0}}},
                {{{1.5, 2.5, 3.5}}, {{-4.0, 6.0, 1699.75}}},
                {{{2.0, 3.0, 4.0}}, {{-3.75, 6.5, 1699.5}}}};
    return s;
}

void expect_positions(const C3dDocument& doc, const C3dSpec& s) {
    ASSERT_EQ(doc.frame_count(), s.frames.size());
    ASSERT_EQ(doc.point_count(), s.labels.size());
    for (std::size_t f = 0; f < s.frames.size(); ++f)
        for (std::size_t p = 0; p < s.labels.size(); ++p)
            for (std::size_t k = 0; k < 3; ++k)
                EXPECT_EQ(doc.positions(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * p + k)),
                          s.frames[f][p][k])
                    << "frame " << f << " point " << p << " axis " << k;
}

std::string c3d_error(const std::string& bytes, const std::string& name = "take.c3d") {
    try {
        parse_c3d(bytes, name);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "(no error)";
}

void put_u16_le(std::string& b, std::size_t at, unsigned v) {
    b[at] = static_cast<char>(v & 0xff);
    b[at + 1] = static_cast<char>((v >> 8) & 0xff);
}

}  // namespace

TEST(C3dReader, IntelIntegerDataIsScaledExactly) {
    C3dSpec s = two_points();
    s.rate_hz = 120.0f;
    s.first_frame = 7;
    const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
    EXPECT_EQ(doc.processor, C3dProcessor::Intel);
    EXPECT_FALSE(doc.float_storage);
    EXPECT_DOUBLE_EQ(doc.scale, 0.25);
    EXPECT_DOUBLE_EQ(doc.rate_hz, 120.0);
    EXPECT_EQ(doc.units, "mm");
    EXPECT_EQ(doc.first_frame, 7u);
    EXPECT_EQ(doc.labels, (std::vector<std::string>{"subj:LELB", "RELB"}));
    EXPECT_TRUE(doc.valid.all());
    expect_positions(doc, s);
}

TEST(C3dReader, IntelFloatDataWithAnalogSamplesBetweenFrames) {
    C3dSpec s = two_points();
    s.float_storage = true;
    s.scale = 0.1f;
    s.analog_values_per_frame = 5;  // an analog channel at 5x the point rate
    const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
    EXPECT_TRUE(doc.float_storage);
    EXPECT_EQ(doc.analog_values_per_frame, 5u);
    expect_positions(doc, s);
}

TEST(C3dReader, DecFloatsAreReadAsIeeeTimesAQuarterWithSwappedWords) {
    C3dSpec s = two_points();
    s.processor = 85;
    s.float_storage = true;
    s.rate_hz = 80.0f;
    const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
    EXPECT_EQ(doc.processor, C3dProcessor::Dec);
    EXPECT_DOUBLE_EQ(doc.rate_hz, 80.0);
    expect_positions(doc, s);
}

TEST(C3dReader, DecIntegerData) {
    C3dSpec s = two_points();
    s.processor = 85;
    const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
    EXPECT_DOUBLE_EQ(doc.scale, 0.25);  // the scale factor itself is a DEC float
    expect_positions(doc, s);
}

TEST(C3dReader, MipsBigEndianIntegerAndFloatData) {
    for (bool floats : {false, true}) {
        C3dSpec s = two_points();
        s.processor = 86;
        s.float_storage = floats;
        s.analog_values_per_frame = 2;
        const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
        EXPECT_EQ(doc.processor, C3dProcessor::Mips);
        EXPECT_DOUBLE_EQ(doc.rate_hz, 100.0);
        EXPECT_EQ(doc.labels[1], "RELB");
        expect_positions(doc, s);
    }
}

TEST(C3dReader, GapsAreInterpolatedLinearlyAndHeldAtTheEndsAndCounted) {
    C3dSpec s;
    s.labels = {"A", "B"};
    for (int f = 0; f < 6; ++f) s.frames.push_back({{{4.0 * f, 0.0, 100.0}}, {{0.0, 8.0 * f, 50.0}}});
    // A: frames 1-2 missing between valid 0 and 3; B: missing at the start (0) and end (4, 5).
    s.gaps = {{1, 0}, {2, 0}, {0, 1}, {4, 1}, {5, 1}};
    const C3dDocument doc = parse_c3d(c3d_bytes(s), "t.c3d");
    EXPECT_FALSE(doc.valid(1, 0));
    EXPECT_TRUE(doc.valid(3, 0));
    EXPECT_FALSE(doc.valid(0, 1));
    std::vector<std::size_t> gaps;
    const Motion m = c3d_motion(doc, gaps);
    EXPECT_EQ(gaps, (std::vector<std::size_t>{2, 3}));
    // A between 0 (x=0) and 3 (x=12): 4, 8.
    EXPECT_DOUBLE_EQ(m.position(1, 0).x(), 4.0);
    EXPECT_DOUBLE_EQ(m.position(2, 0).x(), 8.0);
    EXPECT_DOUBLE_EQ(m.position(2, 0).z(), 100.0);
    // B held at its first valid frame (1: y=8) before it and its last (3: y=24) after.
    EXPECT_DOUBLE_EQ(m.position(0, 1).y(), 8.0);
    EXPECT_DOUBLE_EQ(m.position(4, 1).y(), 24.0);
    EXPECT_DOUBLE_EQ(m.position(5, 1).y(), 24.0);
    EXPECT_DOUBLE_EQ(m.position(3, 1).y(), 24.0);
    EXPECT_EQ(m.units, "mm");
    EXPECT_EQ(m.up_axis, Axis::Z);
}

TEST(C3dReader, LoadsThroughTheReaderTableByExtensionAndByContent) {
    choreoseg::test::TempDir tmp;
    C3dSpec s = two_points();
    s.gaps = {{1, 1}};
    const auto with_ext = (tmp / "take.C3D").string(), without = (tmp / "take").string();
    choreoseg::test::write_file(with_ext, c3d_bytes(s));
    choreoseg::test::write_file(without, c3d_bytes(s));
    for (const auto& path : {with_ext, without}) {
        const LoadedMocap in = load_mocap(path);
        EXPECT_EQ(in.format, "c3d");
        EXPECT_FALSE(in.bvh.has_value());
        EXPECT_EQ(in.motion.joint_names, s.labels);
        EXPECT_DOUBLE_EQ(in.motion.fps, 100.0);
        EXPECT_EQ(in.gap_frames, (std::vector<std::size_t>{0, 1}));
        EXPECT_DOUBLE_EQ(in.motion.position(1, 1).z(), 1699.75);  // midway between 1700 and 1699.5
    }
    EXPECT_DOUBLE_EQ(load_mocap(without, "c3d", 50.0).motion.fps, 50.0);
    // A C3D forced through another reader fails in that reader, naming the file.
    EXPECT_THROW(load_mocap(with_ext, "bvh"), ParseError);
}

TEST(C3dReader, TruncatedHeaderIsAOneLineError) {
    const std::string e = c3d_error(c3d_bytes(two_points()).substr(0, 100));
    EXPECT_EQ(e, "take.c3d: truncated C3D header: the file has 100 bytes, the header block alone is 512");
}

TEST(C3dReader, ParameterPointerBeyondTheFileIsRefused) {
    std::string b = c3d_bytes(two_points());
    b[0] = 50;
    const std::string e = c3d_error(b);
    EXPECT_EQ(e.rfind("take.c3d: the parameter section at block 50 (bytes 25088-25092) runs past the end of the file", 0),
              0u)
        << e;
}

TEST(C3dReader, FrameCountBeyondTheDataIsRefusedBeforeReading) {
    std::string b = c3d_bytes(two_points());
    put_u16_le(b, 8, 30000);  // last frame: 30000 frames claimed, 3 present
    const std::string e = c3d_error(b);
    EXPECT_NE(e.find("take.c3d: the header declares 30000 frames (1-30000) of 16 bytes from block 3, but the file holds"),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(C3dReader, OtherLiesAreNamed) {
    const std::string good = c3d_bytes(two_points());
    std::string key = good;
    key[1] = 0x51;
    EXPECT_EQ(c3d_error(key), "take.c3d: not a C3D file: byte 2 is 0x51, expected the key 0x50");
    std::string proc = good;
    proc[512 + 3] = 90;
    EXPECT_NE(c3d_error(proc).find("unknown processor type 90"), std::string::npos);
    std::string last_before_first = good;
    put_u16_le(last_before_first, 6, 10);
    EXPECT_NE(c3d_error(last_before_first).find("last frame 3 comes before its first frame 10"), std::string::npos);
    // A parameter whose dimensions claim more values than the file has.
    std::string dims = good;
    const auto at = dims.find("LABELS");
    ASSERT_NE(at, std::string::npos);
    dims[at + 6 + 2 + 3] = static_cast<char>(255);  // count of labels
    dims.resize(dims.size() / 512 * 512 - 512 * 1);  // drop the data too
    const std::string e = c3d_error(dims);
    EXPECT_EQ(e.rfind("take.c3d: parameter record at byte ", 0), 0u) << e;
    EXPECT_NE(e.find("(LABELS) values"), std::string::npos) << e;
}

TEST(C3dReader, MarkerLabelsGiveTheBodyMapAndTheElbowAngles) {
    // A T-pose-ish marker set in millimetres, Z up, Vicon names with a subject prefix.
    const std::vector<std::pair<std::string, std::array<double, 3>>> markers = {
        {"vsk:LSHO", {-200, 0, 1450}}, {"vsk:RSHO", {200, 0, 1450}}, {"vsk:LELB", {-250, 0, 1150}},
        {"vsk:RELB", {250, 0, 1150}},  {"vsk:LWRA", {-250, 300, 1150}}, {"vsk:RWRA", {250, 0, 850}},
        {"vsk:LFWT", {-120, 50, 1000}}, {"vsk:RFWT", {120, 50, 1000}}, {"vsk:T10", {0, -100, 1250}},
        {"vsk:LKNE", {-110, 20, 520}},  {"vsk:RKNE", {110, 20, 520}}, {"vsk:LANK", {-100, 0, 80}},
        {"vsk:RANK", {100, 0, 80}},     {"vsk:LHEE", {-100, -60, 40}}, {"vsk:RHEE", {100, -60, 40}},
        {"vsk:LTOE", {-100, 130, 30}},  {"vsk:RTOE", {100, 130, 30}}, {"vsk:LFHD", {-60, 60, 1700}}};
    Motion m;
    m.fps = 80.0;
    m.units = "mm";
    m.positions.resize(2, static_cast<Eigen::Index>(3 * markers.size()));
    for (std::size_t j = 0; j < markers.size(); ++j) {
        m.joint_names.push_back(markers[j].first);
        for (Eigen::Index f = 0; f < 2; ++f)
            for (int k = 0; k < 3; ++k) m.positions(f, static_cast<Eigen::Index>(3 * j) + k) = markers[j].second[k];
    }
    const BodyMap map = resolve_body_map(m);
    EXPECT_EQ(m.joint_names[map.at(Role::LeftElbow)], "vsk:LELB");
    EXPECT_EQ(m.joint_names[map.at(Role::RightWrist)], "vsk:RWRA");
    EXPECT_EQ(m.joint_names[map.at(Role::LeftHip)], "vsk:LFWT");
    EXPECT_EQ(m.joint_names[map.at(Role::Root)], "vsk:T10");
    EXPECT_EQ(m.joint_names[map.at(Role::LeftHeel)], "vsk:LHEE");
    EXPECT_EQ(m.joint_names[map.at(Role::RightToe)], "vsk:RTOE");
    EXPECT_EQ(map.found_by[static_cast<std::size_t>(Role::LeftElbow)], "marker");
    EXPECT_EQ(map.up_axis, Axis::Z);
    EXPECT_EQ(map.units, "mm");
    // Right arm straight down (180 degrees); left forearm at right angles to the upper arm.
    const MotionFeatures feat = compute_features(m, map);
    EXPECT_NEAR(feat.elbow_right_deg[0], 180.0 - std::atan2(50.0, 300.0) * 180.0 / M_PI, 1e-9);
    EXPECT_NEAR(feat.elbow_left_deg[0], 90.0, 1e-9);
}

TEST(C3dReaderSharedData, ChoreoNetTakesHave41MarkersAt80HzAndBothElbows) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "choreonet/raw_c3d");
    struct Take {
        const char* file;
        std::size_t first, last;
    };
    for (const Take t : {Take{"14.c3d", 1, 5051}, Take{"ll_qq_02_2.c3d", 283, 4667}, Take{"mm_tg_02_1.c3d", 128, 448}}) {
        SCOPED_TRACE(t.file);
        const std::string bytes = choreoseg::test::read_file(dir / t.file);
        const C3dDocument doc = parse_c3d(bytes, t.file);
        EXPECT_EQ(doc.point_count(), 41u);
        EXPECT_DOUBLE_EQ(doc.rate_hz, 80.0);
        EXPECT_TRUE(doc.float_storage);
        EXPECT_EQ(doc.processor, C3dProcessor::Intel);
        EXPECT_EQ(doc.units, "mm");
        EXPECT_EQ(doc.first_frame, t.first);
        EXPECT_EQ(doc.frame_count(), t.last - t.first + 1);

        const LoadedMocap in = load_mocap((dir / t.file).string());
        const BodyMap map = resolve_body_map(in.motion);
        const std::string l = in.motion.joint_names[map.at(Role::LeftElbow)];
        const std::string r = in.motion.joint_names[map.at(Role::RightElbow)];
        EXPECT_EQ(l.substr(l.find(':') + 1), "LELB");
        EXPECT_EQ(r.substr(r.find(':') + 1), "RELB");
        EXPECT_EQ(map.up_axis, Axis::Z);
        EXPECT_EQ(map.units, "mm");
        EXPECT_GT(map.height, 1400.0);  // a standing adult, in millimetres
        EXPECT_LT(map.height, 2100.0);
    }
}

// SPDX-License-Identifier: GPL-3.0-or-later
// The BVH reader on small hand-written files: every quirk real exporters have, and every
// malformation with the exact file:line it must report.
#include "choreoseg/motion/bvh_reader.h"

#include <gtest/gtest.h>

#include <fstream>

#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

const char* kTwoJoint =
    "HIERARCHY\n"             // 1
    "ROOT Hips\n"             // 2
    "{\n"                     // 3
    "  OFFSET 0 0 0\n"        // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT Spine\n"         // 6
    "  {\n"                   // 7
    "    OFFSET 0 10 0\n"     // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"  // 9
    "    End Site\n"          // 10
    "    {\n"                 // 11
    "      OFFSET 0 5 0\n"    // 12
    "    }\n"                 // 13
    "  }\n"                   // 14
    "}\n"                     // 15
    "MOTION\n"                // 16
    "Frames: 2\n"             // 17
    "Frame Time: 0.025\n"     // 18
    "1 2 3 4 5 6 7 8 9\n"     // 19
    "-1 -2 -3 -4 -5 -6 -7 -8 -9\n";  // 20

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) s.replace(pos, from.size(), to);
    return s;
}

// The exact message parse_bvh must throw for `text`.
std::string bvh_error(const std::string& text) {
    try {
        parse_bvh(text, "t.bvh");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(BvhReader, ReadsHierarchyChannelsAndFrames) {
    const BvhDocument d = parse_bvh(kTwoJoint, "t.bvh");
    ASSERT_EQ(d.joints.size(), 2u);
    EXPECT_EQ(d.joints[0].name, "Hips");
    EXPECT_EQ(d.joints[0].parent, -1);
    EXPECT_EQ(d.joints[1].name, "Spine");
    EXPECT_EQ(d.joints[1].parent, 0);
    EXPECT_EQ(d.joints[1].offset, Eigen::Vector3d(0, 10, 0));
    ASSERT_EQ(d.joints[0].channels.size(), 6u);
    EXPECT_EQ(d.joints[0].channels[3], Channel::Zrotation);
    EXPECT_EQ(d.joints[1].channels[2], Channel::Yrotation);
    EXPECT_FALSE(d.joints[0].has_end_site);
    EXPECT_TRUE(d.joints[1].has_end_site);
    EXPECT_EQ(d.joints[1].end_site, Eigen::Vector3d(0, 5, 0));
    EXPECT_DOUBLE_EQ(d.frame_time_s, 0.025);
    ASSERT_EQ(d.frames.rows(), 2);
    ASSERT_EQ(d.frames.cols(), 9);
    EXPECT_EQ(d.frames(0, 0), 1.0);
    EXPECT_EQ(d.frames(0, 8), 9.0);
    EXPECT_EQ(d.frames(1, 4), -5.0);
}

TEST(BvhReader, AcceptsCrlfTabsAndHeaderVariants) {
    std::string crlf;
    for (char c : std::string(kTwoJoint)) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    crlf = replace(crlf, "Frames: 2", "Frames:\t2");
    crlf = replace(crlf, "Frame Time: 0.025", "Frame Time:\t.025");
    crlf = replace(crlf, "  OFFSET 0 0 0", "\tOFFSET\t0\t0\t0");
    const BvhDocument d = parse_bvh(crlf, "t.bvh");
    EXPECT_EQ(d.frames.rows(), 2);
    EXPECT_DOUBLE_EQ(d.frame_time_s, 0.025);
    EXPECT_EQ(d.frames(1, 8), -9.0);
}

TEST(BvhReader, AcceptsScientificNotationAndSignsAndColonNames) {
    std::string s = replace(kTwoJoint, "1 2 3 4 5 6 7 8 9", "1e2 -3.55271e-015 +3 .5 -.25 6E-1 7 8 9");
    s = replace(s, "JOINT Spine", "JOINT mixamorig:Spine");
    const BvhDocument d = parse_bvh(s, "t.bvh");
    EXPECT_EQ(d.joints[1].name, "mixamorig:Spine");
    EXPECT_DOUBLE_EQ(d.frames(0, 0), 100.0);
    EXPECT_DOUBLE_EQ(d.frames(0, 1), -3.55271e-15);
    EXPECT_DOUBLE_EQ(d.frames(0, 2), 3.0);
    EXPECT_DOUBLE_EQ(d.frames(0, 3), 0.5);
    EXPECT_DOUBLE_EQ(d.frames(0, 4), -0.25);
    EXPECT_DOUBLE_EQ(d.frames(0, 5), 0.6);
}

TEST(BvhReader, AcceptsSeveralRootsRotationOnlyRootAndChannelLessJoints) {
    const char* text =
        "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Yrotation Xrotation Zrotation\n"
        " JOINT A1 {\n  OFFSET 1 0 0\n  CHANNELS 0\n }\n}\n"
        "ROOT B\n{\n OFFSET 5 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 1e-2\n10 20 30 1 2 3\n\n";
    const BvhDocument d = parse_bvh(text, "t.bvh");
    ASSERT_EQ(d.joints.size(), 3u);
    EXPECT_EQ(d.joints[1].parent, 0);
    EXPECT_TRUE(d.joints[1].channels.empty());
    EXPECT_EQ(d.joints[2].parent, -1);
    EXPECT_EQ(d.joints[2].name, "B");
    EXPECT_DOUBLE_EQ(d.frame_time_s, 0.01);
    EXPECT_EQ(d.frames.cols(), 6);
    EXPECT_EQ(d.frames(0, 3), 1.0);
}

TEST(BvhReader, AcceptsZeroFrames) {
    std::string s = replace(kTwoJoint, "Frames: 2", "Frames: 0");
    s = s.substr(0, s.find("1 2 3"));
    const BvhDocument d = parse_bvh(s, "t.bvh");
    EXPECT_EQ(d.frames.rows(), 0);
}

// One test per malformation, each with the exact message and line.
TEST(BvhReaderErrors, TruncatedMotionNamesTheFramesLine) {
    std::string s = kTwoJoint;
    s = s.substr(0, s.find("-1 -2"));
    EXPECT_EQ(bvh_error(s), "t.bvh:17: 'Frames:' declares 2 frames but the file holds 1 (truncated motion?)");
}

TEST(BvhReaderErrors, TruncatedInsideAFrameIsAShortFrame) {
    std::string s = kTwoJoint;
    s = s.substr(0, s.find("-6 -7"));
    EXPECT_EQ(bvh_error(s), "t.bvh:20: frame 1 has 5 values, expected 9 (short or truncated frame)");
}

TEST(BvhReaderErrors, ShortFrame) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8")),
              "t.bvh:19: frame 0 has 8 values, expected 9 (short or truncated frame)");
}

TEST(BvhReaderErrors, LongFrame) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10")),
              "t.bvh:19: frame 0 has 10 values, expected 9");
}

TEST(BvhReaderErrors, UnknownChannel) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Wrotation Yrotation")),
              "t.bvh:9: unknown channel 'Wrotation' in joint 'Spine' (CHANNELS declares 3)");
}

TEST(BvhReaderErrors, ChannelCountLargerThanTheListedChannels) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation")),
              "t.bvh:10: unknown channel 'End' in joint 'Spine' (CHANNELS declares 4)");
}

TEST(BvhReaderErrors, NanValue) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "-4 -5", "-4 nan")), "t.bvh:20: non-finite value 'nan' in frame 1, value 5");
}

TEST(BvhReaderErrors, InfValue) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "1 2 3", "1 inf 3")), "t.bvh:19: non-finite value 'inf' in frame 0, value 2");
}

TEST(BvhReaderErrors, OverflowingValueIsNonFinite) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "1 2 3", "1 2 1e999")), "t.bvh:19: non-finite value '1e999' in frame 0, value 3");
}

TEST(BvhReaderErrors, GarbageValue) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "1 2 3", "1 2x 3")), "t.bvh:19: invalid number '2x' in frame 0, value 2");
}

TEST(BvhReaderErrors, ZeroFrameTime) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "Frame Time: 0.025", "Frame Time: 0")),
              "t.bvh:18: frame time must be positive, found '0'");
}

TEST(BvhReaderErrors, NegativeFrameTime) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "Frame Time: 0.025", "Frame Time: -0.025")),
              "t.bvh:18: frame time must be positive, found '-0.025'");
}

TEST(BvhReaderErrors, FrameCountLowerThanTheFrames) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "Frames: 2", "Frames: 1")),
              "t.bvh:20: more frames than the 1 declared by 'Frames:' on line 17");
}

TEST(BvhReaderErrors, FrameCountHigherThanTheFrames) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "Frames: 2", "Frames: 1000000000000")),
              "t.bvh:17: 'Frames:' declares 1000000000000 frames, but the 46 bytes after the header hold at "
              "most 3 frames of 9 values");
}

TEST(BvhReaderErrors, NegativeFrameCount) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "Frames: 2", "Frames: -2")), "t.bvh:17: negative frame count -2");
}

TEST(BvhReaderErrors, TruncatedHierarchy) {
    std::string s = kTwoJoint;
    s = s.substr(0, s.find("    End Site"));
    EXPECT_EQ(bvh_error(s), "t.bvh:10: file ends in joint 'Spine': missing '}'");
}

TEST(BvhReaderErrors, MissingMotion) {
    std::string s = kTwoJoint;
    s = s.substr(0, s.find("MOTION"));
    EXPECT_EQ(bvh_error(s), "t.bvh:16: file ends inside HIERARCHY: no MOTION section");
}

TEST(BvhReaderErrors, NotABvhFile) {
    EXPECT_EQ(bvh_error("RIFF....WAVEfmt "), "t.bvh:1: expected HIERARCHY, found 'RIFF....WAVEfmt'");
    EXPECT_EQ(bvh_error(""), "t.bvh:1: empty file, expected HIERARCHY");
}

TEST(BvhReaderErrors, BadOffset) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "OFFSET 0 10 0", "OFFSET 0 ten 0")),
              "t.bvh:8: expected an OFFSET value, found 'ten'");
}

TEST(BvhReaderErrors, TooManyChannels) {
    EXPECT_EQ(bvh_error(replace(kTwoJoint, "CHANNELS 3 Zrotation", "CHANNELS 7 Zrotation")),
              "t.bvh:9: CHANNELS count 7 in joint 'Spine' is outside 0..6");
}

TEST(BvhReaderErrors, DeepNestingIsAnErrorNotAStackOverflow) {
    std::string s = "HIERARCHY\nROOT r\n{\n";
    for (int i = 0; i < 5000; ++i) s += "JOINT j\n{\n";
    EXPECT_NE(bvh_error(s).find("nested deeper than"), std::string::npos);
}

TEST(BvhReaderErrors, UnreadableFileNamesThePath) {
    try {
        read_bvh("/no/such/dir/x.bvh");
        FAIL() << "expected ParseError";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()), "/no/such/dir/x.bvh: No such file or directory");
    }
}

TEST(BvhReader, ReadsFromDiskWithThePathInErrors) {
    choreoseg::test::TempDir tmp;
    const auto p = (tmp / "short.bvh").string();
    choreoseg::test::write_file(p, replace(kTwoJoint, "1 2 3 4 5 6 7 8 9", "1 2"));
    try {
        read_bvh(p);
        FAIL() << "expected ParseError";
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()), p + ":19: frame 0 has 2 values, expected 9 (short or truncated frame)");
        EXPECT_EQ(e.line(), 19u);
    }
    choreoseg::test::write_file(p, kTwoJoint);
    EXPECT_EQ(read_bvh(p).frames.rows(), 2);
}

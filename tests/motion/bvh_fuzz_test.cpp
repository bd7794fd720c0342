// SPDX-License-Identifier: GPL-3.0-or-later
// Thousands of randomly truncated and mutated BVH files (seeded, so failures reproduce):
// the reader must either return a consistent document or throw a one-line ParseError that
// names the file and a line inside it. Anything else (a crash, another exception, a
// document whose shape lies) fails.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

constexpr int kMutantsPerSource = 1500;
// Mutating a whole 2 MB take thousands of times would take minutes; the hierarchy and a few
// frames hold every construct the parser handles.
constexpr std::size_t kFramesKept = 8;

// Keeps the hierarchy and the first `frames` frames, fixing "Frames:" to match.
std::string keep_frames(const std::string& text, std::size_t frames) {
    const auto motion = text.find("MOTION");
    const auto frames_pos = text.find("Frames:", motion);
    const auto time_line_end = text.find('\n', text.find("Frame Time", frames_pos));
    std::string out = text.substr(0, frames_pos) + "Frames: " + std::to_string(frames) + "\n" +
                      text.substr(text.find("Frame Time", frames_pos), time_line_end + 1 - text.find("Frame Time", frames_pos));
    std::size_t pos = time_line_end + 1;
    for (std::size_t f = 0; f < frames && pos < text.size(); ++f) {
        const auto end = text.find('\n', pos);
        out += text.substr(pos, end == std::string::npos ? std::string::npos : end + 1 - pos);
        pos = end == std::string::npos ? text.size() : end + 1;
    }
    return out;
}

std::string mutate(const std::string& src, std::mt19937& rng) {
    std::string s = src;
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    static const std::string kAlphabet = "0123456789.-+eE \t\r\n{}:nanifINFxXYZ#\0\xff";
    const int edits = 1 + static_cast<int>(pick(3));
    for (int e = 0; e < edits && !s.empty(); ++e) {
        switch (pick(7)) {
            case 0: s.resize(pick(s.size())); break;                                   // truncate
            case 1: s[pick(s.size())] = kAlphabet[pick(kAlphabet.size())]; break;       // replace a byte
            case 2: s.erase(pick(s.size()), 1 + pick(16)); break;                       // delete a run
            case 3: s.insert(pick(s.size()), 1, kAlphabet[pick(kAlphabet.size())]); break;  // insert a byte
            case 4: {                                                                    // duplicate a line
                const auto at = s.find('\n', pick(s.size()));
                if (at == std::string::npos) break;
                const auto end = s.find('\n', at + 1);
                s.insert(at + 1, s.substr(at + 1, end == std::string::npos ? std::string::npos : end - at));
                break;
            }
            case 5: {                                                                    // a wild number
                static const char* kWords[] = {"nan", "-inf", "1e400", "99999999999999999999", "-0", ".", "e5", "+"};
                s.insert(pick(s.size()), std::string(" ") + kWords[pick(8)] + " ");
                break;
            }
            default: s[pick(s.size())] = static_cast<char>(pick(256)); break;          // any byte
        }
    }
    return s;
}

void check_outcome(const std::string& text, const std::string& name, int& parsed, int& rejected) {
    try {
        const BvhDocument d = parse_bvh(text, name);
        ASSERT_FALSE(d.joints.empty());
        ASSERT_EQ(static_cast<std::size_t>(d.frames.cols()), d.frames.rows() > 0 ? d.channel_count() : static_cast<std::size_t>(d.frames.cols()));
        ASSERT_TRUE(d.frames.allFinite());
        ASSERT_GT(d.frame_time_s, 0.0);
        for (std::size_t j = 0; j < d.joints.size(); ++j) ASSERT_LT(d.joints[j].parent, static_cast<int>(j));
        const Motion m = forward_kinematics(d);
        ASSERT_EQ(m.frame_count(), static_cast<std::size_t>(d.frames.rows()));
        ++parsed;
    } catch (const ParseError& e) {
        const std::string w = e.what();
        ASSERT_EQ(w.rfind(name + ":", 0), 0u) << w;
        ASSERT_EQ(w.find('\n'), std::string::npos) << w;
        ASSERT_GE(e.line(), 1u) << w;
        ASSERT_LE(e.line(), 1u + static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'))) << w;
        ++rejected;
    }
}

void fuzz(const std::string& source, unsigned seed) {
    std::mt19937 rng(seed);
    int parsed = 0, rejected = 0;
    for (int i = 0; i < kMutantsPerSource; ++i) {
        const std::string m = mutate(source, rng);
        check_outcome(m, "mutant.bvh", parsed, rejected);
        if (::testing::Test::HasFatalFailure()) {
            ADD_FAILURE() << "seed " << seed << " mutant " << i;
            return;
        }
    }
    // Both outcomes occur: the mutations are neither all harmless nor all fatal.
    EXPECT_GT(parsed, kMutantsPerSource / 50);
    EXPECT_GT(rejected, kMutantsPerSource / 2);
}

}  // namespace

// Runs without shared data: a BVH our own writer produced, with mixed channel layouts.
TEST(BvhFuzz, GeneratedFileGivesOnlyCleanErrorsOrValidDocuments) {
    BvhDocument d;
    BvhJoint root;
    root.name = "Hips";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                     Channel::Xrotation, Channel::Yrotation};
    BvhJoint a;
    a.name = "mixamorig:LeftUpLeg";
    a.parent = 0;
    a.offset = {10, -5, 0.5};
    a.channels = {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation};
    a.has_end_site = true;
    a.end_site = {0, -40, 0};
    BvhJoint b = a;
    b.name = "Spine";
    b.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Xrotation,
                  Channel::Yrotation, Channel::Zrotation};
    d.joints = {root, a, b};
    d.frame_time_s = 1.0 / 120.0;
    d.frames = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(kFramesKept), 15) * 90.0;
    std::ostringstream out;
    write_bvh(d, out);
    fuzz(out.str(), 1234);
}

TEST(BvhFuzz, RealFilesGiveOnlyCleanErrorsOrValidDocuments) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "bvh_variety");
    unsigned seed = 1;
    // CRLF and tabs; ':' names and 6-channel joints; Perfume's layout.
    for (const char* f : {"bvh_variety/test_mocapbank.bvh", "bvh_variety/test_freebvh.bvh", "perfume/A_test.bvh"}) {
        const auto path = *choreoseg::test::shared_data_dir() / f;
        if (!std::filesystem::exists(path)) continue;
        const std::string source = keep_frames(choreoseg::test::read_file(path), kFramesKept);
        ASSERT_EQ(parse_bvh(source, f).frames.rows(), static_cast<Eigen::Index>(kFramesKept)) << f;
        fuzz(source, seed++);
    }
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Every BVH in shared/data parses, with the sizes SOURCES.md documents, positions that a
// second FK implementation agrees with, and a lossless write -> read round trip.
#include <gtest/gtest.h>

#include <sstream>

#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "reference_fk.h"
#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

struct Expected {
    const char* file;
    std::size_t joints;
    std::size_t end_sites;
    long frames;
    double frame_time_s;
};

// From shared/data/bvh_variety/SOURCES.md and shared/data/perfume/SOURCES.md.
const Expected kFiles[] = {
    {"bvh_variety/cmu_01_01.bvh", 31, 7, 2751, 0.0083333},
    {"bvh_variety/animdraw_cmu1006_dance.bvh", 27, 7, 2872, 0.008342},
    {"bvh_variety/Indian_Dance_Odissi005.bvh", 19, 0, 4500, 0.008333},
    {"bvh_variety/Hip_Hop_Dancing_mixamo.com.bvh", 55, 15, 135, 0.0333333},
    {"bvh_variety/rokoko_jesse_dance.bvh", 60, 13, 1007, 0.01},
    {"bvh_variety/fair1_dab.bvh", 27, 7, 339, 0.0333333},
    {"bvh_variety/test_freebvh.bvh", 55, 15, 69, 0.0333333},
    {"bvh_variety/test_mocapbank.bvh", 19, 5, 455, 0.033333},
    {"bvh_variety/AV_8Walk_Meredith_HVHA_Rep1.bvh", 23, 7, 1064, 0.008333},
    {"perfume/aachan.bvh", 23, 5, 2820, 0.025},
    {"perfume/kashiyuka.bvh", 23, 5, 2820, 0.025},
    {"perfume/nocchi.bvh", 23, 5, 2820, 0.025},
    {"perfume/A_test.bvh", 23, 5, 1300, 0.025},
    {"perfume/B_test.bvh", 23, 5, 1300, 0.025},
    {"perfume/C_test.bvh", 23, 5, 1300, 0.025},
};

class RealBvh : public ::testing::TestWithParam<Expected> {};

std::string param_name(const ::testing::TestParamInfo<Expected>& info) {
    std::string s = info.param.file;
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

}  // namespace

TEST_P(RealBvh, ParsesWithTheDocumentedSizes) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, GetParam().file);
    const BvhDocument d = read_bvh(path.string());
    EXPECT_EQ(d.joints.size(), GetParam().joints);
    std::size_t end_sites = 0;
    for (const auto& j : d.joints) end_sites += j.has_end_site;
    EXPECT_EQ(end_sites, GetParam().end_sites);
    EXPECT_EQ(d.frames.rows(), GetParam().frames);
    EXPECT_EQ(static_cast<std::size_t>(d.frames.cols()), d.channel_count());
    EXPECT_DOUBLE_EQ(d.frame_time_s, GetParam().frame_time_s);
    EXPECT_TRUE(d.frames.allFinite());
}

TEST_P(RealBvh, ForwardKinematicsAgreesWithAnIndependentImplementation) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, GetParam().file);
    const BvhDocument d = read_bvh(path.string());
    const Motion m = forward_kinematics(d);
    ASSERT_EQ(m.frame_count(), static_cast<std::size_t>(d.frames.rows()));
    const bool odissi = std::string(GetParam().file).find("Odissi") != std::string::npos;
    for (Eigen::Index f : {Eigen::Index{0}, d.frames.rows() / 2, d.frames.rows() - 1}) {
        for (std::size_t j = 0; j < d.joints.size(); ++j) {
            const Eigen::Vector3d got = m.position(static_cast<std::size_t>(f), j);
            if (!odissi) {
                const Eigen::Vector3d want = choreoseg::test::reference_position(d, j, f);
                EXPECT_LT((got - want).norm(), 1e-9 * (1.0 + want.norm())) << d.joints[j].name << " frame " << f;
            }
            // Rotation-only joints keep their bone length whatever the rotations.
            if (d.joints[j].parent >= 0 && d.joints[j].channels.size() == 3) {
                const auto p = static_cast<std::size_t>(d.joints[j].parent);
                EXPECT_NEAR((got - m.position(static_cast<std::size_t>(f), p)).norm(), d.joints[j].offset.norm(), 1e-9)
                    << d.joints[j].name << " frame " << f;
            }
        }
    }
}

TEST_P(RealBvh, RoundTripsThroughTheWriter) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, GetParam().file);
    const BvhDocument a = read_bvh(path.string());
    std::ostringstream out;
    write_bvh(a, out);
    const BvhDocument b = parse_bvh(out.str(), "roundtrip.bvh");
    ASSERT_EQ(b.joints.size(), a.joints.size());
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
        EXPECT_EQ(b.joints[j].name, a.joints[j].name);
        EXPECT_EQ(b.joints[j].parent, a.joints[j].parent);
        EXPECT_EQ(b.joints[j].channels, a.joints[j].channels);
        EXPECT_LT((b.joints[j].offset - a.joints[j].offset).cwiseAbs().maxCoeff(), 1e-6);
        EXPECT_EQ(b.joints[j].has_end_site, a.joints[j].has_end_site);
    }
    EXPECT_NEAR(b.frame_time_s, a.frame_time_s, 1e-9);
    ASSERT_EQ(b.frames.rows(), a.frames.rows());
    ASSERT_EQ(b.frames.cols(), a.frames.cols());
    EXPECT_LT((b.frames - a.frames).cwiseAbs().maxCoeff(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealBvh, ::testing::ValuesIn(kFiles), param_name);

// Odissi's thorax and head carry world positions in their position channels (see
// forward_kinematics.h); the neck must then sit exactly there, and limbs keep their lengths.
TEST(RealBvhQuirks, OdissiWorldPositionChannelsAreReadAsWorld) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, "bvh_variety/Indian_Dance_Odissi005.bvh");
    const BvhDocument d = read_bvh(path.string());
    const Motion m = forward_kinematics(d);
    const auto cols = d.channel_offsets();
    for (std::size_t j = 1; j < d.joints.size(); ++j) {
        if (d.joints[j].channels.size() != 6) continue;
        for (Eigen::Index f : {Eigen::Index{0}, Eigen::Index{2000}}) {
            const Eigen::Vector3d chan = d.frames.block<1, 3>(f, static_cast<Eigen::Index>(cols[j])).transpose();
            EXPECT_LT((m.position(static_cast<std::size_t>(f), j) - chan).norm(), 1e-9) << d.joints[j].name;
        }
    }
}

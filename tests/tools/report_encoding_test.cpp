// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "choreoseg/report_data.h"
#include "choreoseg/report_encoding.h"

namespace choreoseg::report {
namespace {

TEST(ReportBase64, MatchesTheRfc4648Vectors) {
    EXPECT_EQ(base64_encode(""), "");
    EXPECT_EQ(base64_encode("f"), "Zg==");
    EXPECT_EQ(base64_encode("fo"), "Zm8=");
    EXPECT_EQ(base64_encode("foo"), "Zm9v");
    EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
    EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

TEST(ReportBase64, RoundTripsEveryByteValue) {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    for (std::size_t cut = 0; cut < 4; ++cut) {
        const std::string part = bytes.substr(cut);
        EXPECT_EQ(base64_decode(base64_encode(part)), part);
    }
}

TEST(ReportBase64, RejectsTextOutsideTheAlphabet) {
    EXPECT_THROW(base64_decode("Zm9"), std::invalid_argument);
    EXPECT_THROW(base64_decode("Zm*v"), std::invalid_argument);
    EXPECT_THROW(base64_decode("Zg==Zm9v"), std::invalid_argument);
}

TEST(ReportInt16, QuantisesWithinHalfAStepAndUsesTheFullRange) {
    std::vector<float> v;
    for (int i = 0; i < 1000; ++i) v.push_back(static_cast<float>(150.0 * std::sin(i * 0.37) + 20.0));
    v.push_back(-140.0f);
    const auto q = quantise_int16(v, 5.0);
    ASSERT_EQ(q.q.size(), v.size());
    double worst = 0.0;
    int extreme = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        worst = std::max(worst, std::abs(q.origin + q.scale * q.q[i] - v[i]));
        extreme = std::max(extreme, std::abs(static_cast<int>(q.q[i])));
    }
    EXPECT_LE(worst, q.scale / 2 + 1e-4);
    EXPECT_EQ(extreme, 32767);
    EXPECT_NEAR(q.scale, (170.0 - 5.0) / 32767.0, 0.01 / 32767.0);
}

TEST(ReportInt16, DrawsAValueThatIsNotANumberAtTheOrigin) {
    const auto q = quantise_int16({1.0f, NAN, -1.0f, INFINITY}, 0.0);
    EXPECT_EQ(q.q, (std::vector<std::int16_t>{32767, 0, -32767, 0}));
}

TEST(ReportInt16, WritesLittleEndianTwosComplement) {
    EXPECT_EQ(base64_decode(int16_base64({1, -1, 256})), std::string("\x01\x00\xff\xff\x00\x01", 6));
}

TEST(ReportUint16, MapsTheRangeOntoZeroToMaxAndClamps) {
    const auto q = quantise_uint16({0.0, 0.5, 1.0, 2.0, -1.0, NAN}, 0.0, 1.0);
    EXPECT_EQ(q, (std::vector<std::uint16_t>{0, 32768, 65535, 65535, 0, 0}));
}

TEST(ReportCounts, NumberBeatsOneToEightFromEachEightCountStart) {
    const auto c = eight_count_numbers(20, {2, 10});
    const std::vector<int> want = {7, 8, 1, 2, 3, 4, 5, 6, 7, 8, 1, 2, 3, 4, 5, 6, 7, 8, 1, 2};
    EXPECT_EQ(c, want);
}

TEST(ReportCounts, RestartAtAnEightCountThatComesEarly) {
    // A phrase cut short (a grid with a dropped beat): the count restarts at the next start.
    const auto c = eight_count_numbers(10, {0, 5});
    EXPECT_EQ(c, (std::vector<int>{1, 2, 3, 4, 5, 1, 2, 3, 4, 5}));
}

TEST(ReportCounts, WithoutEightCountsCountFromTheFirstBeat) {
    EXPECT_EQ(eight_count_numbers(10, {}), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 1, 2}));
}

}  // namespace
}  // namespace choreoseg::report

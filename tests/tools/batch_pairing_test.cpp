// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <filesystem>

#include "choreoseg/batch_pairing.h"
#include "choreoseg/cli_common.h"
#include "support/test_support.h"

using choreoseg::cli::InputError;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;
using namespace choreoseg::cli::batch;
namespace fs = std::filesystem;

namespace {
void touch(const TempDir& dir, const std::string& rel) {
    const fs::path p = dir.path() / rel;
    fs::create_directories(p.parent_path());
    write_file(p, "x");
}
}  // namespace

TEST(BatchPairing, PairsMocapWithAudioOfTheSameStemSortedById) {
    TempDir d;
    for (const char* f : {"b.bvh", "b.flac", "a.bvh", "a.wav", "c.BVH", "c.MP3", "notes.txt"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 3u);
    EXPECT_EQ(r.items[0].id, "a");
    EXPECT_EQ(r.items[0].mocap, (d / "a.bvh").string());
    EXPECT_EQ(r.items[0].audio, (d / "a.wav").string());
    EXPECT_EQ(r.items[1].id, "b");
    EXPECT_EQ(r.items[1].audio, (d / "b.flac").string());
    EXPECT_EQ(r.items[2].id, "c") << "extensions match case-insensitively";
    for (std::size_t i = 0; i < r.items.size(); ++i) {
        EXPECT_EQ(r.items[i].index, i);
        EXPECT_TRUE(r.items[i].listing_error.empty());
    }
    EXPECT_TRUE(r.warnings.empty());
}

TEST(BatchPairing, PrefersLosslessAudioAndWarnsAboutTheOthers) {
    TempDir d;
    for (const char* f : {"x.bvh", "x.mp3", "x.ogg", "x.wav"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 1u);
    EXPECT_EQ(r.items[0].audio, (d / "x.wav").string());
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[0].find("x.ogg: ignored"), std::string::npos) << r.warnings[0];
}

TEST(BatchPairing, MocapWithoutAudioIsAFailingItemAndAudioWithoutMocapAWarning) {
    TempDir d;
    for (const char* f : {"lonely.bvh", "song.ogg"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 1u);
    EXPECT_EQ(r.items[0].id, "lonely");
    EXPECT_EQ(r.items[0].listing_error,
              (d / "lonely.bvh").string() + ": no audio file with the same stem (.wav, .flac, .ogg, .mp3)");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("song.ogg: ignored, no .bvh"), std::string::npos) << r.warnings[0];
}

TEST(BatchPairing, HiddenFilesAndSubdirectoriesAreIgnoredWithoutRecursive) {
    TempDir d;
    for (const char* f : {".a.bvh", ".a.wav", "sub/b.bvh", "sub/b.wav", "c.bvh", "c.wav"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 1u);
    EXPECT_EQ(r.items[0].id, "c");
}

TEST(BatchPairing, RecursiveIdsJoinSubdirectoriesWithDots) {
    TempDir d;
    for (const char* f : {"salsa/take1.bvh", "salsa/take1.wav", "waltz/take1.bvh", "waltz/take1.ogg", "top.bvh",
                          "top.wav", ".git/x.bvh", ".git/x.wav"})
        touch(d, f);
    const auto r = pair_directory(d.path().string(), true, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 3u);
    EXPECT_EQ(r.items[0].id, "salsa.take1");
    EXPECT_EQ(r.items[0].audio, (d / "salsa/take1.wav").string());
    EXPECT_EQ(r.items[1].id, "top");
    EXPECT_EQ(r.items[2].id, "waltz.take1");
}

TEST(BatchPairing, TwoFilesWithOneIdAreAnError) {
    TempDir d;
    for (const char* f : {"a.b.bvh", "a.b.wav", "a/b.bvh", "a/b.wav"}) touch(d, f);
    EXPECT_THROW(pair_directory(d.path().string(), true, BatchMode::Segment), InputError);
    TempDir e;
    for (const char* f : {"x.wav", "x.WAV", "x.bvh"}) touch(e, f);
    EXPECT_THROW(pair_directory(e.path().string(), false, BatchMode::Segment), InputError);
}

TEST(BatchPairing, BeatsOnlyTakesEveryAudioFile) {
    TempDir d;
    for (const char* f : {"s1.mp3", "s2.flac", "dance.bvh"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::BeatsOnly);
    ASSERT_EQ(r.items.size(), 2u);
    EXPECT_EQ(r.items[0].id, "s1");
    EXPECT_TRUE(r.items[0].mocap.empty());
    EXPECT_EQ(r.items[1].audio, (d / "s2.flac").string());
}

TEST(BatchPairing, NotADirectoryIsAnError) {
    try {
        pair_directory("/no/such/dir", false, BatchMode::Segment);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "/no/such/dir: not a directory");
    }
}

TEST(BatchPairing, C3dTakesPairLikeBvhButJsonDoesNot) {
    TempDir d;
    for (const char* f : {"x.c3d", "x.wav", "y.C3D", "y.mp3", "skeletons.json", "skeletons.wav"}) touch(d, f);
    const auto r = pair_directory(d.path().string(), false, BatchMode::Segment);
    ASSERT_EQ(r.items.size(), 2u);
    EXPECT_EQ(r.items[0].mocap, (d / "x.c3d").string());
    EXPECT_EQ(r.items[0].audio, (d / "x.wav").string());
    EXPECT_EQ(r.items[1].mocap, (d / "y.C3D").string());
    // Dance-with-Melody takes are not paired by stem (see MocapReader::pairs_by_stem).
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("skeletons.wav: ignored, no .bvh/.c3d with the same stem"), std::string::npos)
        << r.warnings[0];
}

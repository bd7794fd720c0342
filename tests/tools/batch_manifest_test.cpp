// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/batch_manifest.h"
#include "choreoseg/cli_common.h"
#include "support/test_support.h"

using choreoseg::cli::InputError;
using namespace choreoseg::cli::batch;

namespace {
const std::string kManifest = "data/set/manifest.csv";

std::string manifest_error(const std::string& text, BatchMode mode = BatchMode::Segment) {
    try {
        parse_manifest(text, kManifest, mode);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST(BatchManifest, ReadsEveryColumnAndResolvesPathsAgainstTheManifest) {
    const auto items = parse_manifest(
        "id,mocap,audio,offset_s,bpm,check_bpm,meter,truth\n"
        "d1,dances/d1.bvh,songs/d1.wav,-1.5,128,64,3,truth/d1.json\n"
        "d2,/abs/d2.bvh,../d2.flac,,,,,\n",
        kManifest, BatchMode::Segment);
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].index, 0u);
    EXPECT_EQ(items[0].id, "d1");
    EXPECT_EQ(items[0].mocap, "data/set/dances/d1.bvh");
    EXPECT_EQ(items[0].audio, "data/set/songs/d1.wav");
    EXPECT_EQ(items[0].truth, "data/set/truth/d1.json");
    EXPECT_DOUBLE_EQ(*items[0].offset_s, -1.5);
    EXPECT_DOUBLE_EQ(*items[0].bpm, 128.0);
    EXPECT_DOUBLE_EQ(*items[0].check_bpm, 64.0);
    EXPECT_EQ(*items[0].meter, 3);
    EXPECT_EQ(items[1].index, 1u);
    EXPECT_EQ(items[1].mocap, "/abs/d2.bvh");
    EXPECT_EQ(items[1].audio, "data/d2.flac");
    EXPECT_FALSE(items[1].offset_s || items[1].bpm || items[1].check_bpm || items[1].meter);
    EXPECT_TRUE(items[1].truth.empty());
}

TEST(BatchManifest, ColumnsMayComeInAnyOrderWithSpacesAndQuotes) {
    const auto items = parse_manifest("audio, id ,mocap\n\"my song, live.wav\",x,\"a b.bvh\"\n", "m.csv",
                                      BatchMode::Segment);
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].id, "x");
    EXPECT_EQ(items[0].audio, "my song, live.wav");
    EXPECT_EQ(items[0].mocap, "a b.bvh");
}

TEST(BatchManifest, BeatsOnlyNeedsNoMocapColumn) {
    const auto items = parse_manifest("id,audio,check_bpm\ns1,s1.mp3,120\n", kManifest, BatchMode::BeatsOnly);
    ASSERT_EQ(items.size(), 1u);
    EXPECT_TRUE(items[0].mocap.empty());
    EXPECT_DOUBLE_EQ(*items[0].check_bpm, 120.0);
    EXPECT_EQ(manifest_error("id,audio\ns1,s1.mp3\n"), kManifest + ":1: missing required column \"mocap\"");
}

TEST(BatchManifest, HeaderOnlyIsAnEmptyBatch) {
    EXPECT_TRUE(parse_manifest("id,mocap,audio\n", kManifest, BatchMode::Segment).empty());
}

TEST(BatchManifest, EmptyFileIsAnError) {
    EXPECT_EQ(manifest_error(""), kManifest + ": empty manifest (expected a header line)");
    EXPECT_EQ(manifest_error("\n\n"), kManifest + ": empty manifest (expected a header line)");
}

TEST(BatchManifest, UnknownColumnIsAnErrorNamingFileAndLine) {
    const std::string e = manifest_error("\nid,mocap,audio,chek_bpm\na,b,c,120\n");
    EXPECT_EQ(e.rfind(kManifest + ":2: unknown column \"chek_bpm\"", 0), 0u) << e;
}

TEST(BatchManifest, DuplicateColumnIsAnError) {
    EXPECT_EQ(manifest_error("id,mocap,audio,bpm,bpm\n"), kManifest + ":1: duplicate column \"bpm\"");
}

TEST(BatchManifest, MissingRequiredColumnsAreErrors) {
    EXPECT_EQ(manifest_error("mocap,audio\n"), kManifest + ":1: missing required column \"id\"");
    EXPECT_EQ(manifest_error("id,mocap\n"), kManifest + ":1: missing required column \"audio\"");
}

TEST(BatchManifest, WrongFieldCountNamesTheRowsLine) {
    EXPECT_EQ(manifest_error("id,mocap,audio\na,\"multi\nline.bvh\",a.wav\nb,b.bvh\n"),
              kManifest + ":4: 2 fields, but the header has 3");
    EXPECT_EQ(manifest_error("id,mocap,audio\na,a.bvh,a.wav,extra\n"), kManifest + ":2: 4 fields, but the header has 3");
}

TEST(BatchManifest, BadIdsAreErrors) {
    EXPECT_EQ(manifest_error("id,mocap,audio\n,a.bvh,a.wav\n"), kManifest + ":2: empty id");
    EXPECT_EQ(manifest_error("id,mocap,audio\nsub/a,a.bvh,a.wav\n"),
              kManifest + ":2: id \"sub/a\" contains a path separator");
    EXPECT_EQ(manifest_error("id,mocap,audio\n.hidden,a.bvh,a.wav\n"), kManifest + ":2: id \".hidden\" starts with '.'");
    EXPECT_EQ(manifest_error("id,mocap,audio\n\"a\tb\",a.bvh,a.wav\n"), kManifest + ":2: id contains a control character");
}

TEST(BatchManifest, DuplicateIdNamesBothLines) {
    EXPECT_EQ(manifest_error("id,mocap,audio\na,a.bvh,a.wav\nb,b.bvh,b.wav\na,c.bvh,c.wav\n"),
              kManifest + ":4: duplicate id \"a\" (first on line 2)");
}

TEST(BatchManifest, EmptyRequiredPathsAreErrors) {
    EXPECT_EQ(manifest_error("id,mocap,audio\na,a.bvh,\n"),
              kManifest + ":2: empty audio path (a take without its soundtrack needs bpm and first_beat_s)");
    EXPECT_EQ(manifest_error("id,mocap,audio,bpm\na,a.bvh,,120\n"),
              kManifest + ":2: empty audio path (a take without its soundtrack needs bpm and first_beat_s)");
    EXPECT_EQ(manifest_error("id,mocap,audio\na,,a.wav\n"), kManifest + ":2: empty mocap path");
}

TEST(BatchManifest, ATakeWithoutAudioGetsAHandGridFromBpmAndFirstBeat) {
    const auto items = parse_manifest("id,mocap,audio,bpm,first_beat_s\na,a.bvh,,130,0.42\n", kManifest,
                                      BatchMode::Segment);
    ASSERT_EQ(items.size(), 1u);
    EXPECT_TRUE(items[0].audio.empty());
    EXPECT_DOUBLE_EQ(*items[0].bpm, 130.0);
    EXPECT_DOUBLE_EQ(*items[0].first_beat_s, 0.42);
    // With audio the grid is heard: a first beat there would be silently ignored, so it is refused.
    EXPECT_EQ(manifest_error("id,mocap,audio,bpm,first_beat_s\na,a.bvh,a.wav,130,0.42\n"),
              kManifest + ":2: first_beat_s builds the grid of a take without audio; this row has audio");
}

TEST(BatchManifest, FirstDownbeatIsReadForRowsWithAndWithoutAudio) {
    const auto items = parse_manifest("id,mocap,audio,bpm,first_beat_s,first_downbeat_s\n"
                                      "a,a.bvh,a.wav,,,12.5\nb,b.bvh,,130,0.42,2.27\nc,c.bvh,c.wav,,,\n",
                                      kManifest, BatchMode::Segment);
    ASSERT_EQ(items.size(), 3u);
    EXPECT_DOUBLE_EQ(*items[0].first_downbeat_s, 12.5);
    EXPECT_DOUBLE_EQ(*items[1].first_downbeat_s, 2.27);
    EXPECT_FALSE(items[2].first_downbeat_s);
    EXPECT_EQ(manifest_error("id,mocap,audio,first_downbeat_s\na,a.bvh,a.wav,-1\n"),
              kManifest + ":2: first_downbeat_s must be a time (s) of at least 0");
}

TEST(BatchManifest, NumbersMustParseWhole) {
    EXPECT_EQ(manifest_error("id,mocap,audio,bpm\na,a.bvh,a.wav,12O\n"), kManifest + ":2: bpm \"12O\" is not a number");
    EXPECT_EQ(manifest_error("id,mocap,audio,offset_s\na,a.bvh,a.wav,1.5s\n"),
              kManifest + ":2: offset_s \"1.5s\" is not a number");
    EXPECT_EQ(manifest_error("id,mocap,audio,offset_s\na,a.bvh,a.wav,nan\n"),
              kManifest + ":2: offset_s \"nan\" is not a number");
    EXPECT_EQ(manifest_error("id,mocap,audio,check_bpm\na,a.bvh,a.wav,-120\n"),
              kManifest + ":2: check_bpm must be positive, got -120");
    EXPECT_EQ(manifest_error("id,mocap,audio,bpm\na,a.bvh,a.wav,0\n"), kManifest + ":2: bpm must be positive, got 0");
}

TEST(BatchManifest, MeterMustBeAWholeNumberOfBeats) {
    for (const char* bad : {"3.5", "1", "13", "four"}) {
        const std::string e = manifest_error(std::string("id,mocap,audio,meter\na,a.bvh,a.wav,") + bad + "\n");
        EXPECT_EQ(e.rfind(kManifest + ":2: meter \"" + bad + "\" is not a whole number", 0), 0u) << e;
    }
}

TEST(BatchManifest, MalformedCsvIsReportedWithItsLine) {
    EXPECT_EQ(manifest_error("id,mocap,audio\na,\"a.bvh,a.wav\n"), kManifest + ":2: unterminated quoted field");
}

TEST(BatchManifest, MissingManifestFileNamesIt) {
    try {
        read_manifest("/no/such/manifest.csv", BatchMode::Segment);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/no/such/manifest.csv: ", 0), 0u) << e.what();
    }
}

TEST(BatchManifest, ReadManifestReadsTheFile) {
    choreoseg::test::TempDir tmp;
    choreoseg::test::write_file(tmp / "m.csv", "id,mocap,audio\nx,x.bvh,x.ogg\n");
    const auto items = read_manifest((tmp / "m.csv").string(), BatchMode::Segment);
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].audio, (tmp / "x.ogg").string());
}

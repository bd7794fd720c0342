// SPDX-License-Identifier: GPL-3.0-or-later
// Input synth cannot use: one line naming the file, exit 1, no output written.
#include <gtest/gtest.h>

#include <fstream>

#include "synth_fixture.h"

namespace choreoseg::test {
namespace {

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

void expect_refused(const CliResult& r, const std::string& names, const std::filesystem::path& out) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "half an output was written";
}

TEST(SynthBadInput, AnEmptyLibraryFolder) {
    TempDir tmp;
    std::filesystem::create_directories(tmp / "empty");
    const auto r = run_cli({"synth", "--library", (tmp / "empty").string(), "--bpm", "120", "--beats", "16", "-o",
                            (tmp / "out.bvh").string()});
    expect_refused(r, (tmp / "empty").string() + ": empty library", tmp / "out.bvh");
}

TEST(SynthBadInput, AnEmptyManifest) {
    TempDir tmp;
    write_file(tmp / "lib.txt", "# nothing yet\n\n");
    const auto r = run_cli({"synth", "--library", (tmp / "lib.txt").string(), "--bpm", "120", "--beats", "16", "-o",
                            (tmp / "out.bvh").string()});
    expect_refused(r, (tmp / "lib.txt").string() + ": empty library", tmp / "out.bvh");
}

TEST(SynthBadInput, PrimitivesTooLongForEverySlot) {
    // 8-beat primitives (the 2 beats the dancer stands after the dance are no primitive).
    SampleLibrary lib("beats8");
    const auto out = lib.tmp() / "out.bvh";
    // A 6-beat song: its only slot is shorter than every primitive.
    const auto r = run_cli({"synth", "--library", lib.dir().string(), "--bpm", "120", "--beats", "6", "-o", out.string()});
    expect_refused(r, lib.dir().string() + ": primitives too long for --bpm 120 --beats 6", out);
    EXPECT_NE(r.err.find("shortest primitive lasts 8 beats"), std::string::npos) << r.err;
}

TEST(SynthBadInput, ASongWithNoBeats) {
    SampleLibrary lib;
    const auto song = lib.tmp() / "silence.wav";
    write_wav_pcm16(song, std::vector<float>(22050 * 5, 0.0f), 22050);
    const auto out = lib.tmp() / "out.bvh";
    const auto r = run_cli({"synth", "--library", lib.dir().string(), "--audio", song.string(), "-o", out.string()});
    expect_refused(r, song.string() + ": no beats", out);
}

TEST(SynthBadInput, MismatchedSkeletonsNameBothFiles) {
    SampleLibrary lib;
    // A second take whose head joint has another name: a different skeleton.
    std::string text = read_file(lib.dir() / "dance.bvh");
    text.replace(text.find("JOINT Head"), 10, "JOINT Skull");
    write_file(lib.dir() / "other.bvh", text);
    auto seg = read_json_file(lib.dir() / "dance.json");
    seg["mocap"]["path"] = "other.bvh";
    write_file(lib.dir() / "other.json", seg.dump());
    const auto out = lib.tmp() / "out.bvh";
    const auto r = run_cli({"synth", "--library", lib.dir().string(), "--bpm", "120", "--beats", "16", "-o", out.string()});
    expect_refused(r, (lib.dir() / "other.bvh").string() + ": skeleton differs from " + (lib.dir() / "dance.bvh").string(),
                   out);
    EXPECT_NE(r.err.find("Skull"), std::string::npos) << r.err;
}

TEST(SynthBadInput, AManifestLineNamingAMissingFile) {
    TempDir tmp;
    write_file(tmp / "lib.txt", "# takes\nmissing.json\n");
    const auto r = run_cli({"synth", "--library", (tmp / "lib.txt").string(), "--bpm", "120", "--beats", "16", "-o",
                            (tmp / "out.bvh").string()});
    expect_refused(r, (tmp / "lib.txt").string() + ":2:", tmp / "out.bvh");
}

TEST(SynthBadInput, NoTargetIsAUsageError) {
    TempDir tmp;
    const auto r = run_cli({"synth", "--library", tmp.path().string(), "-o", (tmp / "out.bvh").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const auto both = run_cli({"synth", "--library", tmp.path().string(), "--bpm", "100", "-o", (tmp / "o.bvh").string()});
    EXPECT_EQ(both.exit_code, 2) << both.err;  // --bpm without --beats
}

TEST(SynthManifest, ListsTakesRelativeToItself) {
    SampleLibrary lib;
    write_file(lib.tmp() / "lib.csv", "# one take\nlib/dance.json,lib/dance.bvh\n");
    const auto out = lib.tmp() / "out.bvh";
    const auto r = run_synth(lib.tmp() / "lib.csv", out, {"--bpm", "140", "--beats", "32"});
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
    EXPECT_EQ(r.plan["library"]["dances"].size(), 1u);
    EXPECT_EQ(r.plan["slots"].size(), 4u);
}

}  // namespace
}  // namespace choreoseg::test

// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats` on bad input: one line naming the file, exit 1, nothing on stdout,
// no output file; or a correct result where the input is odd but valid.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "audio/test_signals.h"
#include "support/test_support.h"

using namespace choreoseg::test;

namespace {
void expect_input_error(const std::string& path, const std::string& needle = "") {
    TempDir out_dir;
    const auto out = (out_dir / "grid.json").string();
    const auto r = run_cli({"beats", path, "-o", out});
    EXPECT_EQ(r.exit_code, 1) << path << ": " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    if (!needle.empty()) {
        EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    }
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out)) << "no half-written output";
}

nlohmann::json expect_no_beats(const std::string& path) {
    const auto r = run_cli({"beats", path});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("no beat found"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["tempo"].is_null());
    EXPECT_TRUE(j["beats"].empty());
    EXPECT_TRUE(j["downbeats"].empty());
    return j;
}
}  // namespace

TEST(BeatsBadInput, MissingEmptyCorruptAndDirectory) {
    TempDir dir;
    expect_input_error((dir / "missing.wav").string(), "No such file");
    write_file(dir / "empty.wav", "");
    expect_input_error((dir / "empty.wav").string());
    write_file(dir / "corrupt.mp3", std::string(10000, '\x13'));
    expect_input_error((dir / "corrupt.mp3").string());
    write_file(dir / "text.wav", "RIFF this is not really a wave file\n");
    expect_input_error((dir / "text.wav").string());
    expect_input_error(dir.path().string(), "directory");
}

TEST(BeatsBadInput, ZeroLengthAudio) {
    TempDir dir;
    const auto p = (dir / "zero.wav").string();
    ASSERT_TRUE(write_sound(p, {}, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    expect_input_error(p, "zero-length");
}

TEST(BeatsBadInput, NanAndInfFloatSamples) {
    TempDir dir;
    std::vector<float> x(22050, 0.25f);
    x[100] = std::nanf("");
    ASSERT_TRUE(write_sound((dir / "nan.wav").string(), x, 22050, SF_FORMAT_WAV | SF_FORMAT_FLOAT));
    expect_input_error((dir / "nan.wav").string(), "NaN or infinite");
    x[100] = -std::numeric_limits<float>::infinity();
    ASSERT_TRUE(write_sound((dir / "inf.wav").string(), x, 22050, SF_FORMAT_WAV | SF_FORMAT_FLOAT));
    expect_input_error((dir / "inf.wav").string(), "NaN or infinite");
}

TEST(BeatsBadInput, TruncatedFileGivesTheBeatsOfWhatIsThere) {
    TempDir dir;
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 11.5);
    s.duration_s = 12;
    const auto full = (dir / "full.wav").string();
    ASSERT_TRUE(write_sound(full, render_drums(s), 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    auto bytes = read_file(full);
    bytes.resize(bytes.size() / 2 + 3);
    write_file(dir / "cut.wav", bytes);
    const auto r = run_cli({"beats", (dir / "cut.wav").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["audio"]["duration_s"].get<double>(), 6.0, 0.1);
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 120, 2.4);
    EXPECT_LE(j["beats"].back().get<double>(), 6.05);
}

TEST(BeatsBadInput, SingleSampleSilenceDcToneAndNoiseHaveNoBeats) {
    TempDir dir;
    const auto one = (dir / "one.wav").string();
    ASSERT_TRUE(write_sound(one, {0.5f}, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    expect_no_beats(one);
    const int rate = 22050;
    std::vector<float> x(static_cast<std::size_t>(10 * rate), 0.0f);
    ASSERT_TRUE(
        write_sound((dir / "silence.wav").string(), x, rate, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    expect_no_beats((dir / "silence.wav").string());
    std::fill(x.begin(), x.end(), 0.5f);
    ASSERT_TRUE(write_sound((dir / "dc.wav").string(), x, rate, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    expect_no_beats((dir / "dc.wav").string());
    std::mt19937 rng(11);
    std::normal_distribution<float> n(0, 0.2f);
    for (auto& v : x) v = n(rng);
    ASSERT_TRUE(
        write_sound((dir / "noise.wav").string(), x, rate, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    expect_no_beats((dir / "noise.wav").string());
}

TEST(BeatsBadInput, ClippedMusicKeepsItsTempo) {
    TempDir dir;
    DrumSpec s;
    s.beats = steady_beats(124, 0.5, 11.5);
    s.duration_s = 12;
    auto x = render_drums(s);
    for (auto& v : x) v = std::clamp(v * 10.0f, -1.0f, 1.0f);
    const auto p = (dir / "clipped.wav").string();
    ASSERT_TRUE(write_sound(p, x, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    const auto r = run_cli({"beats", p});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(nlohmann::json::parse(r.out)["tempo"]["bpm"].get<double>(), 124, 2.5);
}

TEST(BeatsBadInput, CheckBpmOnBeatlessAudioDisagrees) {
    TempDir dir;
    std::vector<float> x(22050 * 5, 0.0f);
    const auto p = (dir / "silence.wav").string();
    ASSERT_TRUE(write_sound(p, x, 22050, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    const auto r = run_cli({"beats", p, "--check-bpm", "120"});
    EXPECT_EQ(r.exit_code, 3);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["check_bpm"]["estimated_bpm"].is_null());
    EXPECT_EQ(j["check_bpm"]["relation"], "other");
    EXPECT_EQ(j["check_bpm"]["agrees"], false);
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Every container/encoding/rate/channel layout decodes to the same beats; fixtures are
// written at test time with libsndfile (never committed).
#include <gtest/gtest.h>

#include <fstream>

#include "audio/test_signals.h"
#include "choreoseg/audio/analyze.h"
#include "support/test_support.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
struct Fixture {
    const char* name;
    int format;
    int rate;
    int channels;
    double tolerance_s;  // lossy codecs shift onsets by their decoder delay
};

class Formats : public ::testing::TestWithParam<Fixture> {};

const DrumSpec& spec() {
    static const DrumSpec s = [] {
        DrumSpec d;
        d.beats = steady_beats(122, 0.5, 11.5);
        d.duration_s = 12;
        return d;
    }();
    return s;
}
}  // namespace

TEST_P(Formats, DecodesAndFindsTheBeats) {
    const Fixture f = GetParam();
    const auto& s = spec();
    auto x = render_drums(s);
    if (f.rate != s.rate) x = resample_naive(x, s.rate, f.rate);
    TempDir dir;
    const auto path = (dir / f.name).string();
    if (!write_sound(path, x, f.rate, f.format, f.channels))
        GTEST_SKIP() << "libsndfile cannot write " << f.name;
    const auto a = audio::analyze_file(path);
    EXPECT_EQ(a.info.sample_rate, f.rate);
    EXPECT_EQ(a.info.channels, f.channels);
    EXPECT_NEAR(a.info.duration_s, 12.0, 0.1);
    ASSERT_TRUE(a.grid.tempo) << f.name;
    EXPECT_NEAR(a.grid.tempo->bpm, 122, 122 * 0.02) << f.name;
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, f.tolerance_s), 0.95) << f.name;
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, Formats,
    ::testing::Values(Fixture{"u8.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_U8, 44100, 1, 0.03},
                      Fixture{"s16.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 2, 0.03},
                      Fixture{"s24.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, 48000, 1, 0.03},
                      Fixture{"s32.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_32, 44100, 1, 0.03},
                      Fixture{"float.wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT, 44100, 1, 0.03},
                      Fixture{"six.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 6, 0.03},
                      Fixture{"low.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 8000, 1, 0.03},
                      Fixture{"high.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, 192000, 2, 0.03},
                      Fixture{"a.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 44100, 2, 0.03},
                      Fixture{"a.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 44100, 2, 0.04},
                      Fixture{"a.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 44100, 2, 0.06}),
    [](const auto& info) {
        std::string n = info.param.name;
        for (auto& c : n)
            if (c == '.') c = '_';
        return n;
    });

TEST(Decode, MissingEmptyAndCorruptFilesThrowNamingTheFile) {
    TempDir dir;
    const auto missing = (dir / "missing.wav").string();
    try {
        audio::analyze_file(missing);
        FAIL() << "no throw";
    } catch (const audio::DecodeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(missing + ":", 0), 0u) << e.what();
    }
    write_file(dir / "empty.wav", "");
    EXPECT_THROW(audio::analyze_file((dir / "empty.wav").string()), audio::DecodeError);
    write_file(dir / "junk.wav", std::string(4096, '\x5a'));
    EXPECT_THROW(audio::analyze_file((dir / "junk.wav").string()), audio::DecodeError);
}

TEST(Decode, ZeroLengthAudioThrows) {
    TempDir dir;
    const auto p = (dir / "zero.wav").string();
    ASSERT_TRUE(write_sound(p, {}, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    try {
        audio::analyze_file(p);
        FAIL() << "no throw";
    } catch (const audio::DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find("zero-length"), std::string::npos) << e.what();
    }
}

// libsndfile sizes a cut WAV by its real data, so the result covers what is there.
TEST(Decode, TruncatedFileGivesTheBeatsOfWhatIsThere) {
    const auto& s = spec();
    TempDir dir;
    const auto p = (dir / "full.wav").string();
    ASSERT_TRUE(write_sound(p, render_drums(s), s.rate, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    auto bytes = read_file(p);
    bytes.resize(bytes.size() / 2 + 1);  // odd cut: half a sample at the end
    write_file(dir / "cut.wav", bytes);
    const auto a = audio::analyze_file((dir / "cut.wav").string());
    EXPECT_NEAR(a.info.duration_s, 6.0, 0.1);
    std::vector<double> first_half;
    for (double t : s.beats)
        if (t < 5.9) first_half.push_back(t);
    EXPECT_GE(hit_rate(first_half, a.grid.beats, 0.03), 0.9);
}

TEST(Decode, NonFiniteFloatSamplesAreRejected) {
    TempDir dir;
    std::vector<float> x(44100, 0.1f);
    x[1234] = std::numeric_limits<float>::infinity();
    const auto p = (dir / "inf.wav").string();
    ASSERT_TRUE(write_sound(p, x, 44100, SF_FORMAT_WAV | SF_FORMAT_FLOAT));
    try {
        audio::analyze_file(p);
        FAIL() << "no throw";
    } catch (const audio::DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find("inf.wav: sample 1234"), std::string::npos)
            << e.what();
    }
}

TEST(Decode, AbsurdSampleRatesAreRejectedNamingTheFile) {
    TempDir dir;
    const std::vector<float> x(4000, 0.1f);
    const auto p = (dir / "rate100.wav").string();
    ASSERT_TRUE(write_sound(p, x, 100, SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    try {
        audio::analyze_file(p);
        FAIL() << "no throw";
    } catch (const audio::DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find(p + ": unsupported sample rate 100 Hz"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(audio::analyze_samples(x.data(), x.size(), 5, {}, "x"), audio::DecodeError);
}

TEST(Decode, EncodedBytesInMemoryGiveTheSameResultAsTheFile) {
    const auto& s = spec();
    TempDir dir;
    const auto p = (dir / "a.flac").string();
    ASSERT_TRUE(write_sound(p, render_drums(s), s.rate, SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 2));
    const auto bytes = read_file(p);
    const auto from_file = audio::analyze_file(p);
    const auto from_memory = audio::analyze_encoded(bytes.data(), bytes.size(), "mem.flac");
    EXPECT_EQ(from_memory.info.path, "mem.flac");
    EXPECT_EQ(from_memory.info.channels, 2);
    EXPECT_EQ(from_memory.grid.beats, from_file.grid.beats);
    EXPECT_THROW(audio::analyze_encoded(bytes.data(), 0, "empty"), audio::DecodeError);
    // A FLAC cut after its header: an error naming it, or a (beatless) result of what is there.
    try {
        const auto cut = audio::analyze_encoded(bytes.data(), 100, "cut");
        EXPECT_TRUE(cut.grid.beats.empty());
    } catch (const audio::DecodeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cut: ", 0), 0u) << e.what();
    }
}

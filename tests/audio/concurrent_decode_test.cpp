// SPDX-License-Identifier: GPL-3.0-or-later
// Decoding mutes stderr (libsndfile's MP3 decoder prints notes there). fd 2 is process-wide,
// so concurrent decodes (batch --jobs N) must leave the real stderr in place afterwards.
#include <sys/stat.h>
#include <unistd.h>

#include <thread>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "decoder.h"
#include "support/test_support.h"
#include "test_signals.h"

namespace {
// `seconds` of steady 120 bpm drums as a 22.05 kHz 16-bit WAV in `dir`.
std::string write_drums_wav(const choreoseg::test::TempDir& dir, double seconds) {
    choreoseg::test::DrumSpec spec;
    spec.beats = choreoseg::test::steady_beats(120, 0.5, seconds);
    spec.duration_s = seconds;
    spec.rate = 22050;
    const std::string wav = (dir / "drums.wav").string();
    EXPECT_TRUE(choreoseg::test::write_sound(wav, choreoseg::test::render_drums(spec), spec.rate,
                                             SF_FORMAT_WAV | SF_FORMAT_PCM_16));
    return wav;
}

bool same_file(const struct stat& a, const struct stat& b) {
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino && a.st_rdev == b.st_rdev;
}
}  // namespace

TEST(ConcurrentDecode, StderrIsTheSameFileAfterParallelDecodes) {
    choreoseg::test::TempDir tmp;
    const std::string wav = write_drums_wav(tmp, 4.0);
    struct stat before {};
    ASSERT_EQ(::fstat(STDERR_FILENO, &before), 0);

    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&] {
            for (int k = 0; k < 6; ++k) (void)choreoseg::audio::analyze_file(wav);
        });
    for (auto& th : threads) th.join();

    struct stat after {};
    ASSERT_EQ(::fstat(STDERR_FILENO, &after), 0);
    EXPECT_TRUE(same_file(after, before));
}

// While a WAV decodes, stderr is the real one: only MP3 decoding mutes it, so another
// thread's message (a batch failure report) is not lost meanwhile.
TEST(ConcurrentDecode, StderrStaysOpenWhileAWavDecodes) {
    choreoseg::test::TempDir tmp;
    const std::string wav = write_drums_wav(tmp, 2.0);
    struct stat real {};
    ASSERT_EQ(::fstat(STDERR_FILENO, &real), 0);
    bool checked = false, same = false;
    std::vector<std::string> warnings;
    choreoseg::audio::decode_file(
        wav, 16000,
        [&](const float*, std::size_t) {
            if (checked) return;
            struct stat now {};
            checked = ::fstat(STDERR_FILENO, &now) == 0;
            same = checked && same_file(now, real);
        },
        warnings);
    ASSERT_TRUE(checked) << "the sink was never called";
    EXPECT_TRUE(same) << "stderr was redirected during a WAV decode";
}

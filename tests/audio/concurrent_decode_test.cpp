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

TEST(ConcurrentDecode, StderrIsTheSameFileAfterParallelDecodes) {
    choreoseg::test::TempDir tmp;
    choreoseg::test::DrumSpec spec;
    spec.beats = choreoseg::test::steady_beats(120, 0.5, 4.0);
    spec.duration_s = 4.0;
    spec.rate = 22050;
    const std::string wav = (tmp / "drums.wav").string();
    ASSERT_TRUE(choreoseg::test::write_sound(wav, choreoseg::test::render_drums(spec), spec.rate,
                                             SF_FORMAT_WAV | SF_FORMAT_PCM_16));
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
    EXPECT_EQ(after.st_dev, before.st_dev);
    EXPECT_EQ(after.st_ino, before.st_ino);
    EXPECT_EQ(after.st_rdev, before.st_rdev);
}

// While a WAV decodes, stderr is the real one: only MP3 decoding mutes it, so another
// thread's message (a batch failure report) is not lost meanwhile.
TEST(ConcurrentDecode, StderrStaysOpenWhileAWavDecodes) {
    choreoseg::test::TempDir tmp;
    choreoseg::test::DrumSpec spec;
    spec.beats = choreoseg::test::steady_beats(120, 0.5, 2.0);
    spec.duration_s = 2.0;
    spec.rate = 22050;
    const std::string wav = (tmp / "drums.wav").string();
    ASSERT_TRUE(choreoseg::test::write_sound(wav, choreoseg::test::render_drums(spec), spec.rate,
                                             SF_FORMAT_WAV | SF_FORMAT_PCM_16));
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
            same = checked && now.st_dev == real.st_dev && now.st_ino == real.st_ino && now.st_rdev == real.st_rdev;
        },
        warnings);
    ASSERT_TRUE(checked) << "the sink was never called";
    EXPECT_TRUE(same) << "stderr was redirected during a WAV decode";
}

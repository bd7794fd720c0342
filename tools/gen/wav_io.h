// SPDX-License-Identifier: GPL-3.0-or-later
// WAV output through libsndfile, written to a temporary file and renamed into place so
// a failure never leaves half a file.
#pragma once

#include <string>
#include <vector>

namespace choreoseg::gen {

// 16-bit PCM WAV from interleaved float samples in [-1, 1]. Throws std::runtime_error
// naming the path when it cannot be written.
void write_wav_pcm16(const std::string& path, const std::vector<float>& interleaved,
                     int sample_rate, int channels);

// Text file, atomically (temp + rename). Throws std::runtime_error naming the path.
void write_text_file(const std::string& path, const std::string& content);

}  // namespace choreoseg::gen

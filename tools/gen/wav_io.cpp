// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/wav_io.h"

#include <sndfile.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace choreoseg::gen {

namespace {
std::string temp_name(const std::string& path) {
    return path + ".tmp." + std::to_string(::getpid());
}

void commit(const std::string& tmp, const std::string& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot write (rename failed)");
    }
}
}  // namespace

void write_wav_pcm16(const std::string& path, const std::vector<float>& interleaved,
                     int sample_rate, int channels) {
    SF_INFO info{};
    info.samplerate = sample_rate;
    info.channels = channels;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    const std::string tmp = temp_name(path);
    SNDFILE* f = sf_open(tmp.c_str(), SFM_WRITE, &info);
    if (!f) throw std::runtime_error(path + ": cannot write: " + sf_strerror(nullptr));
    // Clip rather than wrap should a sample ever exceed full scale.
    sf_command(f, SFC_SET_CLIPPING, nullptr, SF_TRUE);
    const sf_count_t frames =
        static_cast<sf_count_t>(interleaved.size() / static_cast<std::size_t>(channels));
    const sf_count_t written = sf_writef_float(f, interleaved.data(), frames);
    const int close_err = sf_close(f);
    if (written != frames || close_err != 0) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot write all samples");
    }
    commit(tmp, path);
}

void write_text_file(const std::string& path, const std::string& content) {
    const std::string tmp = temp_name(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error(path + ": cannot write");
        }
    }
    commit(tmp, path);
}

}  // namespace choreoseg::gen

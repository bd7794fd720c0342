// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_audio.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/report_encoding.h"

namespace choreoseg::report {

namespace {
SampledSeries peak_envelope(const std::string& path, double& duration_s) {
    SF_INFO info{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
    if (!f) throw cli::InputError(path + ": cannot decode audio (" + sf_strerror(nullptr) + ")");
    SampledSeries env;
    const auto per_step = std::max<sf_count_t>(1, static_cast<sf_count_t>(std::lround(info.samplerate * kEnvelopeStep_s)));
    // The true step: a whole number of samples (221 at 22.05 kHz is 10.02 ms, not 10).
    env.step_s = static_cast<double>(per_step) / info.samplerate;
    std::vector<float> buf(static_cast<std::size_t>(per_step * info.channels));
    sf_count_t got = 0;
    double loudest = 0.0;
    while ((got = sf_readf_float(f, buf.data(), per_step)) > 0) {
        double peak = 0.0;
        for (sf_count_t i = 0; i < got * info.channels; ++i) peak = std::max(peak, std::abs(static_cast<double>(buf[static_cast<std::size_t>(i)])));
        env.values.push_back(peak);
        loudest = std::max(loudest, peak);
    }
    sf_close(f);
    if (loudest > 0.0)
        for (double& v : env.values) v /= loudest;
    duration_s = info.samplerate > 0 ? static_cast<double>(info.frames) / info.samplerate : 0.0;
    return env;
}
}  // namespace

AudioTrack read_audio_track(const std::string& path, const std::vector<float>& novelty, double rate_hz) {
    AudioTrack t;
    t.envelope = peak_envelope(path, t.duration_s);
    if (!novelty.empty() && rate_hz > 0.0) {
        t.novelty.step_s = 1.0 / rate_hz;
        const float hi = *std::max_element(novelty.begin(), novelty.end());
        for (float v : novelty) t.novelty.values.push_back(hi > 0.0f ? v / hi : 0.0);
    }
    return t;
}

AudioTrack read_audio_track(const std::string& path) {
    // The novelty is the beat tracker's own input, so the page shows what it heard.
    const auto a = audio::analyze_file(path);
    return read_audio_track(path, a.novelty, a.frame_rate_hz);
}

std::string audio_data_uri(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw cli::InputError(path + ": cannot read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string mime = ext == ".wav"    ? "audio/wav"
                             : ext == ".flac" ? "audio/flac"
                             : ext == ".ogg"  ? "audio/ogg"
                             : ext == ".mp3"  ? "audio/mpeg"
                                              : "application/octet-stream";
    return "data:" + mime + ";base64," + base64_encode(bytes.str());
}

}  // namespace choreoseg::report

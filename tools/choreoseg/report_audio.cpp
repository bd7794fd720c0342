// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_audio.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/report_encoding.h"

namespace choreoseg::report {

AudioTrack audio_track(const pipeline::HeardSong& song) {
    AudioTrack t;
    t.duration_s = song.info.duration_s;
    t.envelope.step_s = song.envelope.step_s;
    const auto& peaks = song.envelope.peaks;
    const double loudest = peaks.empty() ? 0.0 : *std::max_element(peaks.begin(), peaks.end());
    for (float v : peaks) t.envelope.values.push_back(loudest > 0.0 ? v / loudest : static_cast<double>(v));
    if (!song.novelty.empty() && song.novelty_rate_hz > 0.0) {
        t.novelty.step_s = 1.0 / song.novelty_rate_hz;
        const float hi = *std::max_element(song.novelty.begin(), song.novelty.end());
        for (float v : song.novelty) t.novelty.values.push_back(hi > 0.0f ? v / hi : 0.0);
    }
    return t;
}

AudioTrack hear_audio_track(const std::string& path) {
    pipeline::GridFromAudio spec{path, {}};
    spec.analysis.envelope_step_s = kEnvelopeStep_s;
    auto heard = pipeline::grid_for(spec);
    return audio_track(pipeline::HeardSong{spec.analysis, *heard.audio, std::move(heard.novelty),
                                           heard.novelty_rate_hz, std::move(heard.envelope)});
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

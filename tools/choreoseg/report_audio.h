// SPDX-License-Identifier: GPL-3.0-or-later
// The soundtrack as the report draws it: a peak envelope (read here with libsndfile, only
// for drawing) and the onset novelty the audio module's beat tracker works from.
#pragma once

#include <string>

#include "choreoseg/report_data.h"

namespace choreoseg::report {

// One envelope value per this many seconds: 10 ms shows every drum hit at any zoom a
// screen can show, and 70 s of it is 7,000 values.
inline constexpr double kEnvelopeStep_s = 0.01;

struct AudioTrack {
    double duration_s = 0.0;
    SampledSeries envelope;  // peak |sample| per step, scaled so the loudest step is 1
    SampledSeries novelty;   // scaled to 0..1
};

// Throws InputError naming the file when it cannot be decoded.
AudioTrack read_audio_track(const std::string& path);
// The same, with the novelty the beat tracker already computed for this file (rate_hz
// frames per second), so the soundtrack is analysed once.
AudioTrack read_audio_track(const std::string& path, const std::vector<float>& novelty, double rate_hz);

// The file as a data: URI (for --embed-audio), its MIME type from the extension.
std::string audio_data_uri(const std::string& path);

}  // namespace choreoseg::report

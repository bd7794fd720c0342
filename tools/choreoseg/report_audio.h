// SPDX-License-Identifier: GPL-3.0-or-later
// The soundtrack as the report draws it: the peak envelope and the onset novelty the beat
// tracker worked from, both measured by the one decode that heard the song.
#pragma once

#include <string>

#include "choreoseg/pipeline/segment_result.h"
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

// The song a segmentation run heard (asked for with hearing.envelope_step_s =
// kEnvelopeStep_s), scaled for drawing; nothing is decoded again.
AudioTrack audio_track(const pipeline::HeardSong& song);

// Hears `path` once (the pipeline's default tracker, as `beats` does) for a page that has no
// run of its own (report --segments). Throws InputError naming the file when it cannot be
// decoded.
AudioTrack hear_audio_track(const std::string& path);

// The file as a data: URI (for --embed-audio), its MIME type from the extension.
std::string audio_data_uri(const std::string& path);

}  // namespace choreoseg::report

// SPDX-License-Identifier: GPL-3.0-or-later
// Hearing the beat grid of a song: decode, onset novelty, tempo, beats, bars, 8-counts.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "choreoseg/audio/beat_grid.h"

namespace choreoseg::audio {

struct AudioInfo {
    std::string path;
    int sample_rate = 0;  // of the file, before resampling
    int channels = 0;
    double duration_s = 0;
};

enum class Tracker { Choreoseg, Aubio };

// The tempo and no-beat decisions a user (or the accuracy script's cross-validation) may
// move. Defaults are the cross-validated choice recorded in docs/beat-accuracy.md.
struct TrackerTunables {
    double tempo_prior_center_bpm = 130.0;     // centre of the log-normal tempo prior
    double tempo_prior_width_octaves = 0.9;    // its standard deviation
    // Below this normalised autocorrelation of the onset curve at the beat period there is
    // no beat (noise, a held sound).
    double min_periodicity = 0.12;
};

struct AnalysisOptions {
    double min_bpm = 60, max_bpm = 200;
    TrackerTunables tunables;
    std::optional<double> bpm;  // hold the tempo near this value (the paper's setting)
    std::optional<int> meter;   // beats per bar; decided from the music when absent
    std::optional<double> first_downbeat_s;
    Tracker tracker = Tracker::Choreoseg;
};

struct AudioAnalysis {
    AudioInfo info;
    BeatGrid grid;
    std::vector<std::string> warnings;  // e.g. "no beat found"; the CLI prints them on stderr
    // Onset novelty at frame_rate_hz (frame k is centred at k / frame_rate_hz seconds), for
    // reports that want to draw it. Empty for the aubio tracker.
    std::vector<float> novelty;
    double frame_rate_hz = 0;
    // Normalised autocorrelation of the onset curve at the chosen beat period, the no-beat
    // gate's statistic; nullopt when the gate was never reached (silence, aubio, too short).
    std::optional<double> periodicity;
};

// A file that cannot be decoded. what(): "PATH: problem", one line.
class DecodeError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws DecodeError (unreadable, corrupt, empty, NaN/Inf samples) and std::invalid_argument
// (inconsistent options).
AudioAnalysis analyze_file(const std::string& path, const AnalysisOptions& opts = {});

// The same analysis of an encoded file (WAV, FLAC, OGG, MP3 bytes) held in memory, e.g. for
// fuzzing; `name` stands in for the path in messages and AudioInfo::path.
AudioAnalysis analyze_encoded(const void* data, std::size_t size, const std::string& name,
                              const AnalysisOptions& opts = {});

// The same analysis on mono samples already in memory (tests, generators). `name` is used in
// messages and AudioInfo::path.
AudioAnalysis analyze_samples(const float* samples, std::size_t n, int sample_rate,
                              const AnalysisOptions& opts = {},
                              const std::string& name = "<memory>");

}  // namespace choreoseg::audio

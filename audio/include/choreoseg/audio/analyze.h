// SPDX-License-Identifier: GPL-3.0-or-later
// Hearing the beat grid of a song: decode, onset novelty, tempo, beats, bars, 8-counts.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/audio/bpm_check.h"

namespace choreoseg::audio {

struct AudioInfo {
    std::string path;
    int sample_rate = 0;  // of the file, before resampling
    int channels = 0;
    double duration_s = 0;
};

enum class Tracker { Choreoseg, Aubio, Net };  // Net: learned activation (beat_activation.h)

enum class BarPhase { Rule, Learned };
// Rule, though Learned scores higher out of fold (downbeat F 0.546 against 0.529,
// docs/beat-accuracy.md): it moves the downbeats and 8-counts of every heard grid, and what
// that does to segmentation on heard grids is not measured yet.
inline constexpr BarPhase kDefaultBarPhase = BarPhase::Rule;

// The tempo and no-beat decisions a user (or the accuracy script's cross-validation) may
// move. Defaults are the cross-validated choice recorded in docs/beat-accuracy.md.
struct TrackerTunables {
    // Gaussian smoothing (standard deviation) of the onset curve: soft onsets spread out.
    double novelty_smooth_s = 0.02;
    // Centre and standard deviation of the log-normal tempo prior: the comb peak the level
    // candidates come from is the strongest under it, and the level model's log-tempo terms
    // are measured in it (its weights were fitted at 130 BPM, 0.9 octave).
    double tempo_prior_center_bpm = 130.0;
    double tempo_prior_width_octaves = 0.9;
    // No beat below this normalised autocorrelation of the onset curve at the beat period
    // (-1: never).
    double min_periodicity = -1.0;
    // No beat when the onsets' spectral flux (95th percentile over the audible 10 ms frames,
    // nepers summed over bins) is below this: a held chord or tone, whatever its loudness.
    double min_onset_flux = 1.5;
    // No beat when the flux's 95th percentile is less than this many times its median:
    // stationary noise changes evenly, music in onsets.
    double min_flux_peakiness = 1.45;
    // Share of the learned beat activation (beat_activation.h) in the curve the beat dynamic
    // programme reads, the onset novelty taking the rest (0: the onset novelty alone, no
    // network run). Tempo level, no-beat gate and bars stay with the onset features: the
    // network places beats better, the onset features choose the tempo level better.
    double beat_net_weight = 0.0;
    // Weight of the learned downbeat activation among the bar-phase cues (kick 2, harmony 1,
    // accent 0.5; each a standardised contrast of the beats a phase puts on bar lines); 0: not
    // used. The network runs when this or beat_net_weight is above 0.
    double downbeat_net_weight = 0.0;
};

struct AnalysisOptions {
    // 13% of the annotated GTZAN dev clips lie outside 60-200 BPM (fast swing up to 270,
    // ballads near 50); 50-250 lets the tempo-level model reach 97% of them, and it chose
    // well enough there to raise Acc1 out of fold (docs/beat-accuracy.md).
    double min_bpm = 50, max_bpm = 250;
    TrackerTunables tunables;
    std::optional<double> bpm;  // hold the tempo near this value (the paper's setting)
    std::optional<int> meter;   // beats per bar; decided from the music when absent
    std::optional<double> first_downbeat_s;
    Tracker tracker = Tracker::Choreoseg;
    // Tracker::Net, or the default tracker with a tunables.*_net_weight above 0: beat-network
    // weights file to use instead of the shipped ones (empty: shipped).
    std::string beat_model;
    // Weights file of the tempo-level decision (tools/train/fit_tempo_level.py) to use
    // instead of the shipped ones (empty: shipped); the cross-validation's per-fold models.
    std::string tempo_model;
    // How meter and first downbeat are chosen: the hand-weighted cues and bass step
    // (Rule) or the learned score over the same cues (Learned, docs/beat-accuracy.md).
    BarPhase bar_phase = kDefaultBarPhase;
    // BarPhase::Learned: weights file (tools/train/fit_bar_phase.py) to use instead of the
    // shipped ones (empty: shipped); the cross-validation's per-fold models.
    std::string bar_model;
    // Also measure the song's peak envelope, one value per this many seconds (0: none): a
    // drawing of the waveform then comes from this decode instead of a second one.
    double envelope_step_s = 0.0;
};

// The largest |sample| of each step, over every channel at the file's own rate (full scale
// 1), for drawing the waveform.
struct PeakEnvelope {
    double step_s = 0.0;  // the true step: a whole number of the file's samples
    std::vector<float> peaks;
};

// One bar reading the bar decision weighed: `meter` beats per bar, the first downbeat on beat
// `first_downbeat`, and its cues (audio/src/bar_phase_model.h: kBarFeatureNames), for fitting
// the learned choice (tools/train/fit_bar_phase.py).
struct BarCandidate {
    int meter = 4;
    std::size_t first_downbeat = 0;
    std::vector<double> features;
};

// The no-beat gate's statistics (see TrackerTunables).
struct BeatEvidence {
    std::optional<double> periodicity;  // nullopt: too short for a tempo
    double onset_flux = 0;
    double flux_peakiness = 0;
};

struct AudioAnalysis {
    AudioInfo info;
    BeatGrid grid;
    std::vector<std::string> warnings;  // e.g. "no beat found"; the CLI prints them on stderr
    // Onset novelty at frame_rate_hz (frame k is centred at k / frame_rate_hz seconds), for
    // reports that want to draw it. Empty for the aubio tracker.
    std::vector<float> novelty;
    double frame_rate_hz = 0;
    // The metrical levels of free listening with the tempo-level model's probabilities, most
    // probable first (its BPM is grid.tempo's before the fine refinement); empty when the
    // tempo was given (--bpm) or the tracker has no level model (aubio, net).
    std::vector<TempoLevel> tempo_levels;
    // What the no-beat gate judged; nullopt when it was never reached (silence, aubio).
    std::optional<BeatEvidence> evidence;
    // Empty unless AnalysisOptions::envelope_step_s asked for it.
    PeakEnvelope envelope;
    // The bar readings the default tracker weighed (empty for aubio and net, or no beat).
    std::vector<BarCandidate> bar_candidates;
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

// SPDX-License-Identifier: GPL-3.0-or-later
// Synthesized instruments, each added into a mono buffer at an exact onset time. Every
// voice's attack starts at its onset sample (no pre-delay), so a hit's energy rises at
// the time the truth names.
#pragma once

#include <vector>

#include "gen/rng.h"

namespace choreoseg::gen {

class MonoBuffer {
  public:
    MonoBuffer(int sample_rate, double duration_s);
    int sample_rate() const { return sample_rate_; }
    std::vector<double>& samples() { return samples_; }
    const std::vector<double>& samples() const { return samples_; }
    // First sample at or after t.
    long sample_at(double t_s) const;

  private:
    int sample_rate_;
    std::vector<double> samples_;
};

// Pitched sine sweep (~150 Hz falling to ~50 Hz) with a short click: the low-band
// onset a tracker hears as a beat.
void add_kick(MonoBuffer& b, double t_s, double gain);
// Band-limited noise burst plus a ~190 Hz body.
void add_snare(MonoBuffer& b, double t_s, double gain, Rng& rng);
// High-passed noise; `open` rings longer.
void add_hihat(MonoBuffer& b, double t_s, double gain, bool open, Rng& rng);
// Long high-passed noise wash: the phrase accent.
void add_crash(MonoBuffer& b, double t_s, double gain, Rng& rng);
// Plucked bass note (fundamental + 2nd harmonic, fast attack, exponential decay).
void add_bass_note(MonoBuffer& b, double t_s, double length_s, double freq_hz, double gain);
// Soft pad note (a few detuned partials, slow attack and release): harmony without onsets.
void add_pad_note(MonoBuffer& b, double t_s, double length_s, double freq_hz, double gain,
                  double attack_s);

double midi_to_hz(double midi_note);

}  // namespace choreoseg::gen

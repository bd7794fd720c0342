// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/voices.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace choreoseg::gen {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Kick: the sweep is what makes it sound like a kick rather than a tone.
constexpr double kKickStartHz = 150.0;
constexpr double kKickEndHz = 48.0;
constexpr double kKickSweepTauS = 0.035;  // pitch falls quickly, as a drum head does
constexpr double kKickDecayTauS = 0.12;
constexpr double kKickLengthS = 0.45;
constexpr double kAttackS = 0.001;  // 1 ms ramp: no click artefact before the onset

constexpr double kSnareBodyHz = 190.0;
constexpr double kSnareDecayTauS = 0.06;
constexpr double kSnareLengthS = 0.25;

constexpr double kHatClosedTauS = 0.018;
constexpr double kHatOpenTauS = 0.12;
constexpr double kCrashTauS = 0.6;
constexpr double kCrashLengthS = 2.0;

constexpr double kBassDecayTauS = 0.35;
constexpr double kReleaseS = 0.02;  // end every note smoothly

double attack_env(double t_s, double attack_s) { return t_s < attack_s ? t_s / attack_s : 1.0; }

// A one-pole high-pass coefficient for cutoff fc.
double hp_alpha(double fc_hz, int sr) {
    const double rc = 1.0 / (kTwoPi * fc_hz);
    const double dt = 1.0 / sr;
    return rc / (rc + dt);
}

template <typename F>
void add_samples(MonoBuffer& b, double t_s, double length_s, F&& value_at) {
    auto& s = b.samples();
    const long start = b.sample_at(t_s);
    const long n = static_cast<long>(length_s * b.sample_rate());
    const double sr = b.sample_rate();
    for (long i = 0; i < n && start + i < static_cast<long>(s.size()); ++i) {
        if (start + i < 0) continue;
        // Time since the exact onset (sub-sample accurate).
        const double dt = (start + i) / sr - t_s;
        s[static_cast<std::size_t>(start + i)] += value_at(std::max(dt, 0.0));
    }
}

// Noise burst through a chain of two one-pole high-passes with an exponential envelope.
void add_noise_burst(MonoBuffer& b, double t_s, double gain, double tau_s, double length_s,
                     double hp_hz, Rng& rng) {
    const double a = hp_alpha(hp_hz, b.sample_rate());
    double x_prev = 0, y1 = 0, y1_prev = 0, y2 = 0;
    add_samples(b, t_s, length_s, [&](double dt) {
        const double x = rng.uniform(-1.0, 1.0);
        y1 = a * (y1 + x - x_prev);
        x_prev = x;
        y2 = a * (y2 + y1 - y1_prev);
        y1_prev = y1;
        return gain * y2 * attack_env(dt, kAttackS) * std::exp(-dt / tau_s);
    });
}
}  // namespace

MonoBuffer::MonoBuffer(int sample_rate, double duration_s)
    : sample_rate_(sample_rate),
      samples_(static_cast<std::size_t>(std::llround(duration_s * sample_rate)), 0.0) {}

long MonoBuffer::sample_at(double t_s) const {
    return static_cast<long>(std::ceil(t_s * sample_rate_ - 1e-9));
}

double midi_to_hz(double midi_note) { return 440.0 * std::pow(2.0, (midi_note - 69.0) / 12.0); }

void add_kick(MonoBuffer& b, double t_s, double gain) {
    add_samples(b, t_s, kKickLengthS, [&](double dt) {
        // Phase of a frequency falling exponentially from start to end.
        const double span = kKickStartHz - kKickEndHz;
        const double phase =
            kTwoPi *
            (kKickEndHz * dt + span * kKickSweepTauS * (1.0 - std::exp(-dt / kKickSweepTauS)));
        const double env = attack_env(dt, kAttackS) * std::exp(-dt / kKickDecayTauS);
        const double tail = std::min(1.0, (kKickLengthS - dt) / kReleaseS);
        return gain * env * tail * std::sin(phase);
    });
}

void add_snare(MonoBuffer& b, double t_s, double gain, Rng& rng) {
    add_noise_burst(b, t_s, 0.8 * gain, kSnareDecayTauS, kSnareLengthS, 1500.0, rng);
    add_samples(b, t_s, kSnareLengthS, [&](double dt) {
        return 0.5 * gain * attack_env(dt, kAttackS) * std::exp(-dt / (0.5 * kSnareDecayTauS)) *
               std::sin(kTwoPi * kSnareBodyHz * dt);
    });
}

void add_hihat(MonoBuffer& b, double t_s, double gain, bool open, Rng& rng) {
    const double tau = open ? kHatOpenTauS : kHatClosedTauS;
    const double hp_hz = std::min(7000.0, 0.3 * b.sample_rate());
    add_noise_burst(b, t_s, gain, tau, 6.0 * tau, hp_hz, rng);
}

void add_crash(MonoBuffer& b, double t_s, double gain, Rng& rng) {
    const double hp_hz = std::min(4000.0, 0.25 * b.sample_rate());
    add_noise_burst(b, t_s, gain, kCrashTauS, kCrashLengthS, hp_hz, rng);
}

void add_bass_note(MonoBuffer& b, double t_s, double length_s, double freq_hz, double gain) {
    add_samples(b, t_s, length_s, [&](double dt) {
        const double env = attack_env(dt, 0.004) * std::exp(-dt / kBassDecayTauS) *
                           std::min(1.0, (length_s - dt) / kReleaseS);
        return gain * env *
               (std::sin(kTwoPi * freq_hz * dt) + 0.35 * std::sin(2.0 * kTwoPi * freq_hz * dt));
    });
}

void add_pad_note(MonoBuffer& b, double t_s, double length_s, double freq_hz, double gain,
                  double attack_s) {
    const double release_s = std::min(0.25, 0.5 * length_s);
    add_samples(b, t_s, length_s, [&](double dt) {
        double env = std::min(1.0, dt / attack_s);
        env = std::min(env, (length_s - dt) / release_s);
        env = std::max(env, 0.0);
        // Detuned partials make it a pad; the quiet octave adds warmth.
        const double v = std::sin(kTwoPi * freq_hz * dt) + std::sin(kTwoPi * freq_hz * 1.003 * dt) +
                         0.3 * std::sin(kTwoPi * 2.0 * freq_hz * dt);
        return gain * env * v / 2.3;
    });
}

}  // namespace choreoseg::gen

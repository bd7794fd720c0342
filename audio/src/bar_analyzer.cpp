// SPDX-License-Identifier: GPL-3.0-or-later
#include "bar_analyzer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "novelty.h"

namespace choreoseg::audio {

namespace {
using Chroma = std::array<double, 12>;

// Bass chroma relative to its strongest pitch class, log(1 + gain x): the scale of the song
// drops out and pitch classes 20 dB under the root still count a little.
constexpr double kBassChromaGain = 100.0;

double window_max(const std::vector<float>& x, double frame, int r) {
    const long c = std::lround(frame);
    float m = 0;
    for (long i = c - r; i <= c + r; ++i)
        if (i >= 0 && i < static_cast<long>(x.size()))
            m = std::max(m, x[static_cast<std::size_t>(i)]);
    return m;
}

// Mean chroma (log-compressed, unit length) over each beat span [b_i, b_i+1).
std::vector<Chroma> beat_chroma(const std::vector<double>& beats, const OnsetFeatures& f) {
    std::vector<Chroma> out(beats.size());
    const std::size_t n = f.frames();
    for (std::size_t i = 0; i < beats.size(); ++i) {
        const auto a = static_cast<std::size_t>(std::max(0.0, beats[i]));
        const double end =
            i + 1 < beats.size() ? beats[i + 1] : beats[i] + (i > 0 ? beats[i] - beats[i - 1] : 50);
        const auto b = std::min(n, static_cast<std::size_t>(std::max(0.0, end)));
        Chroma c{};
        for (std::size_t t = a; t < b; ++t)
            for (std::size_t k = 0; k < 12; ++k) c[k] += f.chroma[t * 12 + k];
        double norm = 0;
        for (auto& v : c) v = std::log1p(1e4 * v / std::max<std::size_t>(1, b - a)), norm += v * v;
        norm = std::sqrt(norm);
        if (norm > 0)
            for (auto& v : c) v /= norm;
        out[i] = c;
    }
    return out;
}

// Bass chroma of each beat: the long-window frame nearest the beat's middle (its window
// spans about one beat), log-compressed and unit length; and that frame's bass energy.
struct BeatBass {
    std::vector<Chroma> chroma;
    std::vector<double> energy;
};

BeatBass beat_bass(const std::vector<double>& beats, double onset_fps, const BassChroma& bass) {
    BeatBass out{std::vector<Chroma>(beats.size()), std::vector<double>(beats.size(), 0.0)};
    const std::size_t n = bass.frames();
    if (n == 0) return out;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        const double step =
            i + 1 < beats.size() ? beats[i + 1] - beats[i] : (i > 0 ? beats[i] - beats[i - 1] : 50);
        const double mid_s = (beats[i] + 0.5 * step) / onset_fps;
        const auto k = static_cast<std::size_t>(
            std::clamp<long>(std::lround(mid_s * bass.frame_rate_hz), 0, static_cast<long>(n) - 1));
        const float* e = &bass.chroma[k * 12];
        double peak = 0, total = 0;
        for (std::size_t j = 0; j < 12; ++j) peak = std::max<double>(peak, e[j]), total += e[j];
        out.energy[i] = total;
        if (peak <= 0) continue;
        Chroma& c = out.chroma[i];
        double norm = 0;
        for (std::size_t j = 0; j < 12; ++j) {
            c[j] = std::log1p(kBassChromaGain * e[j] / peak);
            norm += c[j] * c[j];
        }
        norm = std::sqrt(norm);
        for (auto& v : c) v /= norm;
    }
    return out;
}

// A bass line sounds through the beats; a kick's low end dies away between kicks. So the
// quieter beats (20th percentile of bass energy) must stay within `min_ratio` of the louder
// ones (80th percentile) before the bass chroma is trusted as harmony.
bool bass_line_sustained(std::vector<double> energy, double min_ratio) {
    if (energy.size() < 5) return false;
    std::sort(energy.begin(), energy.end());
    const double quiet = energy[energy.size() / 5];
    const double loud = energy[energy.size() * 4 / 5];
    return loud > 0 && quiet >= min_ratio * loud;
}

// 1 - cosine between the mean chroma of beats [i, i+span) and [i-span, i).
std::vector<double> chroma_change(const std::vector<Chroma>& c, std::size_t span) {
    std::vector<double> out(c.size(), 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
        Chroma before{}, after{};
        std::size_t nb = 0, na = 0;
        for (std::size_t k = 1; k <= span && k <= i; ++k, ++nb)
            for (std::size_t j = 0; j < 12; ++j) before[j] += c[i - k][j];
        for (std::size_t k = 0; k < span && i + k < c.size(); ++k, ++na)
            for (std::size_t j = 0; j < 12; ++j) after[j] += c[i + k][j];
        if (!nb || !na) continue;
        double dot = 0, n1 = 0, n2 = 0;
        for (std::size_t j = 0; j < 12; ++j)
            dot += before[j] * after[j], n1 += before[j] * before[j], n2 += after[j] * after[j];
        if (n1 > 0 && n2 > 0) out[i] = 1 - dot / std::sqrt(n1 * n2);
    }
    return out;
}

// Standardised contrast of the cue at positions phase, phase+m, ... against all beats.
// (x[k] - mean) / sd over all of x; 0 when x is flat.
double standardised(const std::vector<double>& x, std::size_t k) {
    double mean = 0, var = 0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    for (double v : x) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(x.size()));
    return sd > 1e-12 ? (x[k] - mean) / sd : 0.0;
}

double contrast(const std::vector<double>& x, std::size_t m, std::size_t phase) {
    if (x.size() < 2 * m) return 0;
    double mean = 0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    double var = 0;
    for (double v : x) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(x.size()));
    if (sd <= 1e-12) return 0;
    double s = 0;
    std::size_t cnt = 0;
    for (std::size_t i = phase; i < x.size(); i += m) s += x[i], ++cnt;
    return cnt ? (s / static_cast<double>(cnt) - mean) / sd : 0;
}

double energy_between_frames(const OnsetFeatures& f, double a, double b) {
    const auto n = static_cast<double>(f.frames());
    a = std::clamp(a, 0.0, n);
    b = std::clamp(b, 0.0, n);
    double s = 0;
    for (auto t = static_cast<std::size_t>(a); t < static_cast<std::size_t>(b); ++t)
        s += f.frame_energy[t];
    return b > a ? s / (b - a) : 0;
}
}  // namespace

BarResult analyse_bars(const std::vector<double>& beats, const OnsetFeatures& f,
                       const std::vector<float>& novelty, std::optional<int> meter,
                       std::optional<std::size_t> first_downbeat_beat, const BarParams& p,
                       const std::vector<float>* learned_downbeat) {
    BarResult res;
    res.meter = meter.value_or(4);
    if (beats.size() < 2) return res;
    const auto kick_curve = low_band_onset(f, 3);
    std::vector<double> kick(beats.size()), accent(beats.size()), learned(beats.size(), 0.0);
    const bool has_learned = learned_downbeat != nullptr;
    const bool use_learned = has_learned && p.learned_downbeat_weight > 0;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        kick[i] = window_max(kick_curve, beats[i], p.search_frames);
        accent[i] = window_max(novelty, beats[i], p.search_frames);
        if (has_learned) learned[i] = window_max(*learned_downbeat, beats[i], p.search_frames);
    }
    const auto chroma = beat_chroma(beats, f);
    const auto bass = beat_bass(beats, f.frame_rate_hz, f.bass);
    const bool bass_held = bass_line_sustained(bass.energy, p.bass_sustain_min_ratio);
    std::vector<int> meters = meter ? std::vector<int>{*meter} : std::vector<int>{4, 3};
    for (int m : meters) {
        const auto um = static_cast<std::size_t>(std::max(1, m));
        const auto harm = chroma_change(chroma, um);
        const auto bass_change = chroma_change(bass.chroma, um);
        for (std::size_t ph = 0; ph < um; ++ph) {
            BarFeatures x{};
            x[static_cast<std::size_t>(BarFeature::Kick)] = contrast(kick, um, ph);
            x[static_cast<std::size_t>(BarFeature::Harmony)] = contrast(harm, um, ph);
            x[static_cast<std::size_t>(BarFeature::Accent)] = contrast(accent, um, ph);
            const double bc = contrast(bass_change, um, ph);
            x[static_cast<std::size_t>(BarFeature::BassChange)] = bc;
            x[static_cast<std::size_t>(BarFeature::BassChangeHeld)] = bass_held ? bc : 0.0;
            x[static_cast<std::size_t>(BarFeature::LearnedDownbeat)] = has_learned ? contrast(learned, um, ph) : 0.0;
            x[static_cast<std::size_t>(BarFeature::Triple)] = m == 3 ? 1.0 : 0.0;
            res.candidates.push_back({m, ph, std::vector<double>(x.begin(), x.end())});
        }
    }
    auto rule_score = [&](const BarCandidate& c) {
        const auto& x = c.features;
        return p.kick_weight * x[static_cast<std::size_t>(BarFeature::Kick)] +
               p.harmony_weight * x[static_cast<std::size_t>(BarFeature::Harmony)] +
               p.accent_weight * x[static_cast<std::size_t>(BarFeature::Accent)] +
               (use_learned ? p.learned_downbeat_weight * x[static_cast<std::size_t>(BarFeature::LearnedDownbeat)]
                            : 0.0) -
               (c.meter == 3 ? p.triple_margin : 0.0);
    };
    auto model_score = [&](const BarCandidate& c) {
        BarFeatures x{};
        std::copy(c.features.begin(), c.features.end(), x.begin());
        return p.model->score(x);
    };
    double best = -1e300;
    for (const auto& c : res.candidates) {
        const double s = p.model ? model_score(c) : rule_score(c);
        if (s > best) best = s, res.meter = c.meter, res.first_downbeat = c.first_downbeat;
    }
    // A given downbeat says where the bar starts, not how long it is: the meter is decided over
    // every phase as above (restricting each meter to the given phase would let a 3/4 bar win
    // merely because the music's own 4/4 bar lines fall elsewhere), then the phase is pinned.
    if (first_downbeat_beat) res.first_downbeat = *first_downbeat_beat % static_cast<std::size_t>(res.meter);
    // In an even meter the kicks often fall on 1 and 3 alike, so the cues above can put the
    // bar half a bar late (the commonest GTZAN error). Between the two strong beats the bass
    // decides: the bass line moves to the new chord's root on the bar line. (The learned
    // choice weighs the bass change itself.)
    if (!p.model && p.bass_decides_half_bar && !first_downbeat_beat && res.meter % 2 == 0 && res.meter >= 4 &&
        bass_held) {
        const auto um = static_cast<std::size_t>(res.meter);
        const auto bass_change = chroma_change(bass.chroma, um);
        const std::size_t alt = (res.first_downbeat + um / 2) % um;
        if (contrast(bass_change, um, alt) >
            contrast(bass_change, um, res.first_downbeat) + p.bass_min_gap_z)
            res.first_downbeat = alt;
    }

    // 8-count phase: sections (and so phrase cues) begin on every other downbeat. Each cue
    // is standardised over the downbeats, then the two parities compete.
    const auto um = static_cast<std::size_t>(res.meter);
    const auto harm2 = chroma_change(chroma, 2 * um);
    std::vector<float> bright_curve(f.frames());
    for (std::size_t t = 0; t < f.frames(); ++t)
        bright_curve[t] =
            f.band_flux[t * kBands + kBands - 2] + f.band_flux[t * kBands + kBands - 1];
    std::vector<std::size_t> downs;
    for (std::size_t i = res.first_downbeat; i < beats.size(); i += um) downs.push_back(i);
    std::vector<double> c_harm, c_step, c_bright, c_fill;
    for (std::size_t i : downs) {
        const double beat =
            i + 1 < beats.size() ? beats[i + 1] - beats[i] : beats[i] - beats[i - 1];
        const double bar = static_cast<double>(um) * beat;
        const double before = energy_between_frames(f, beats[i] - bar, beats[i]);
        const double after = energy_between_frames(f, beats[i], beats[i] + bar);
        c_harm.push_back(harm2[i]);
        c_step.push_back((before > 0 && after > 0) ? std::log(after / before) : 0.0);
        c_bright.push_back(window_max(bright_curve, beats[i], p.search_frames));
        // A fill leads into the phrase: onset density in the beat before the downbeat.
        double fill = 0;
        const auto a0 = static_cast<long>(std::lround(beats[i] - beat + p.search_frames));
        const auto a1 = static_cast<long>(std::lround(beats[i] - p.search_frames));
        for (long t = std::max(0L, a0); t < a1 && t < static_cast<long>(novelty.size()); ++t)
            fill += novelty[static_cast<std::size_t>(t)];
        c_fill.push_back(fill);
    }
    std::array<double, 2> phrase{};
    std::array<int, 2> counts{};
    for (std::size_t k = 0; k < downs.size(); ++k) {
        phrase[k % 2] += p.phrase_harmony_weight * standardised(c_harm, k) +
                         p.phrase_energy_weight * standardised(c_step, k) +
                         p.phrase_accent_weight * standardised(c_bright, k) +
                         p.phrase_fill_weight * standardised(c_fill, k);
        ++counts[k % 2];
    }
    res.eight_count_phase = 0;
    if (counts[0] && counts[1] && phrase[1] / counts[1] > phrase[0] / counts[0])
        res.eight_count_phase = 1;
    if (first_downbeat_beat) {
        // The given downbeat starts an 8-count.
        const std::size_t idx = (*first_downbeat_beat - res.first_downbeat) / um;
        res.eight_count_phase = idx % 2;
    }
    return res;
}

}  // namespace choreoseg::audio

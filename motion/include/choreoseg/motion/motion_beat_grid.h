// SPDX-License-Identifier: GPL-3.0-or-later
// The beat heard from the dancer: tempo, beats, meter and 8-count phase from the motion alone,
// as the same BeatGrid the audio module produces (tracker "motion"), on the mocap clock.
//
// A dancer's body is periodic at the beat and at the bar: weight effort falls to a minimum
// where a move stops on the beat (Shiratori et al. 2004), the feet swing between footfalls,
// the pelvis bounces. The grid is the constant tempo that best explains those periodicities
// over the whole danced part of the take (a Fourier tempogram of three body signals), with
// the tempo level chosen under a prior, the meter from the bar-level periodicities, the beat
// phase from weight effort and count one where the dancing starts (dances start on "one"),
// unless the edges of the dance's repeated figures put the bar line elsewhere.
#pragma once

#include <optional>
#include <string>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

struct MotionGridParams {
    // Tempo range searched (beats per minute), as `choreoseg beats --min-bpm/--max-bpm`.
    double min_bpm = 60.0;
    double max_bpm = 200.0;
    // Beats per bar when known; otherwise 3 or 4 from the motion.
    std::optional<int> meter;
    // Tempo level prior: a log-normal weight centred here, in octaves. The body is as periodic
    // at half and double the beat as at the beat (left-right alternation, eighth-note steps);
    // among those levels a listener's tactus sits near 110 BPM. Both chosen leave-one-dance-out
    // on the Dance-with-Melody, Perfume and generated takes (docs/motion-grid.md).
    double prior_center_bpm = 110.0;
    double prior_width_octaves = 0.5;
    // Coarse tempogram step, then the refinement's half-width and step around the best (with a
    // parabola through the top three): 0.2 BPM is finer than the spectral resolution of a 70 s
    // take (0.9 BPM); the refinement sums every harmonic of the bar, which pins the period far
    // better than the beat-rate peak alone.
    double coarse_step_bpm = 0.2;
    double refine_half_width_bpm = 0.4;
    double refine_step_bpm = 0.02;
    // Beat phase. In duple meter weight effort has its minima on the beat (Shiratori et al.):
    // beats sit about half a period after the peak of its beat-rate component. On the seven
    // Dance-with-Melody 4/4 takes (exact grids, 67-126 BPM) that peak lies a steady share of a
    // beat before the beat (0.49 +- 0.05 beat, against 321 +- 92 ms in time), so the lag is a
    // share of a beat, not a fixed time. Chosen leave-one-dance-out on those takes alone for
    // where their beats sit (least mean |median timing| against the exact grid): the folds
    // choose 0.47 or 0.48, which tie within 0.001 beat; 0.47, because at 0.48 the count-one
    // evidence from repeated figures flips on the stick-figure test dancers (docs/motion-grid.md).
    // In triple meter (the waltzes, whose bar is one rise-and-fall) the beat-rate component is
    // weak and the bar's strong: beats follow the bar-rate component's peak by this many beats
    // (modulo one), chosen leave-one-dance-out for beat F on the waltzes.
    double duple_phase_after_peak_beats = 0.47;
    double triple_phase_after_bar_peak_beats = 0.8;
    // Count one of a waltz: the beat nearest this many beats after the bar-rate component's peak
    // (modulo a bar); negative = the beat nearest where the dancing starts, as in duple meter.
    // Chosen leave-one-dance-out among the three beats of the bar and the start rule for okada's
    // F1 on the motion grid: every fold chose 1.8 (docs/motion-grid.md).
    double triple_one_after_bar_peak_beats = 1.8;
    // Count one in duple meter is moved to the beat of the bar where the dance's repeated figures
    // begin and end (motion/repetition.h) when that beat's mean repetition change stands at least
    // this z-score above the other beats' (0 = count one where the dancing starts): a dancer who
    // holds "one" still and starts moving on "two" is otherwise counted in a beat late, and a
    // take without clear repeats keeps the start rule. Chosen leave-one-dance-out on the 4/4
    // dances for okada's F1 on the motion grid (docs/motion-grid.md).
    double duple_one_min_repetition_z = 2.0;
    // Beats may follow the dancer: each beat of the constant grid moved to the phase the same rule
    // finds in a Hann window of +-this many beats around it, for a take whose tempo wanders or
    // whose frames were resampled unevenly. Off (0) by default: chosen leave-one-dance-out over
    // 0-16 beats, every 4/4 fold and 9 of 10 waltz folds keep one constant grid, because the
    // body's beat-rate phase wanders by up to half a beat with the steps even where the tempo
    // is exactly constant (docs/motion-grid.md).
    double follow_half_window_beats = 0.0;
    // "No beat" honesty. The peak of the tempogram is compared with what the largest of its
    // independent bins would reach on noise; the confidence is 1 - noise / peak, and below
    // min_confidence the take has no beat (a non-rhythmic take scores about 0.15).
    double min_confidence = 0.2;
    // A body whose median weight effort is below this (rad/s summed over 14 bones, as the
    // motion-beat detector's prominence) is standing, not dancing: no beat at all.
    double min_active_effort_rad_s = 1.0;
    // The danced part: from the first to the last frame whose weight effort, averaged over
    // activity_window_s, reaches this fraction of the take's median (a dancer who stands still
    // before the music starts is not counted in).
    double activity_fraction = 0.3;
    double activity_window_s = 0.5;
    // A tempo needs this many beats of the slowest tempo searched inside the danced part.
    double min_danced_beats = 8.0;
};

struct MotionGrid {
    audio::BeatGrid grid;  // mocap time: seconds from frame 0; tempo nullopt = no beat
    double confidence = 0.0;          // of the tempo (0..1), also in grid.tempo
    double meter_confidence = 0.0;    // |triple - duple| / (triple + duple) bar evidence, 0..1
    // Duple meter: how far the beat of the bar where repeated figures begin stands above the
    // others (z-score; 0 when not measured), and whether count one was moved there.
    double count_one_repetition_z = 0.0;
    bool count_one_from_repetition = false;
    double active_start_s = 0.0;      // the danced part, where the grid's beats lie
    double active_end_s = 0.0;
    std::string no_beat_reason;       // why tempo is nullopt ("" when there is a beat)
};

// Throws std::invalid_argument for an empty range (min_bpm >= max_bpm) or a non-positive fps.
MotionGrid motion_beat_grid(const Motion& motion, const BodyMap& map, const MotionFeatures& features,
                            const MotionGridParams& params = {});

}  // namespace choreoseg::motion

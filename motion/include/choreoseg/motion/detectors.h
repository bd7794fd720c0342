// SPDX-License-Identifier: GPL-3.0-or-later
// The motion detectors of Okada et al. section 4: symmetry changes (4.2) and footsteps (4.3),
// plus Shiratori et al.'s motion beats (weight-effort minima). Every threshold is in seconds
// or relative to body height, so one default holds at any frame rate and in any unit.
#pragma once

#include <optional>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/candidates.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

struct SymmetryParams {
    // Arms count as symmetric while |theta_R - theta_L| is below this. The paper gives no
    // value; 20 deg is about the spread of elbow angles a dancer shows when "the same" pose
    // is held on both sides.
    double theta_dif_threshold_deg = 20.0;
    // Runs shorter than this are not trusted: the paper's 7 frames at Perfume's 40 fps.
    double min_run_s = 0.175;
    // A frame is symmetric only if the arms agree throughout this distance either side of
    // it: in an alternating phrase (one arm pumps, then the other) the elbows pass through
    // the same angle for about 0.3 s between the two arms' moves, which is a coincidence of
    // posture, not symmetry. Only which runs exist depends on it: each switch is still
    // reported where theta_dif itself crosses the threshold.
    double agreement_half_window_s = 0.2;
    // Each switch then moves to where the change begins: back (or, for a return to symmetry,
    // forward) to the neighbouring local minimum of theta_dif, at most this far, as onset
    // detectors backtrack to the preceding energy minimum. Arms leave a pose gradually, so
    // the threshold is crossed after the change has begun (by up to 0.25 s in the sample).
    double backtrack_max_s = 0.5;
    // With a beat grid: also require runs of at least this many beats (0 = off).
    double min_run_beats = 0.0;
};

struct FootstepParams {
    // A foot is planted when its slowest point moves slower than this many body heights per
    // second (0.15 h/s is about 0.25 m/s: a planted foot in mocap jitters well below it, a
    // swinging foot moves at 2-5 m/s).
    double contact_speed_hps = 0.15;
    // Hysteresis: once planted, the foot stays planted until it is this many times faster.
    double release_speed_factor = 2.0;
    // Lift-off: the foot also leaves the ground when it speeds up faster than this (body
    // heights per second^2), even before it reaches the release speed (paper 4.3).
    double liftoff_accel_hps2 = 3.0;
    // Below this height above the estimated floor (body heights) the foot is in contact
    // whatever speed says (paper 4.3; 0.02 h is about 3.5 cm).
    double floor_contact_height_h = 0.02;
    // Above this height over the floor (body heights) the foot is not in contact however
    // slowly it moves: the top of a swing, a slow leg raise (0.05 h is about 8 cm, above any
    // planted foot point and below any real lift).
    double max_contact_height_h = 0.05;
    // Contacts shorter than this are jitter, not steps.
    double min_contact_s = 0.08;
    // Swings shorter than this are jitter inside one contact, not two steps.
    double min_swing_s = 0.08;
};

struct MotionBeatParams {
    // Weight effort is smoothed over this window before looking for minima.
    double smoothing_s = 0.1;
    // A minimum must be the lowest value within this distance either side: motion beats
    // closer than about 0.25 s (240 BPM) are not separate stops.
    double half_window_s = 0.125;
    // ... and weight effort must rise by at least this much on both sides within that window:
    // a still body has minima everywhere in its noise, a stop is only a stop after motion
    // (1 rad/s summed over the 14 bones is about 4 deg/s per bone).
    double min_prominence_rad_s = 1.0;
};

struct DetectorParams {
    FeatureParams features;
    SymmetryParams symmetry;
    FootstepParams footsteps;
    MotionBeatParams motion_beats;
};

// A maximal run of frames [start_frame, end_frame] judged symmetric or asymmetric.
struct SymmetryRun {
    std::size_t start_frame = 0;
    std::size_t end_frame = 0;
    bool symmetric = false;
};

struct SymmetryAnalysis {
    std::vector<SymmetryRun> runs;                // covering every frame, after short runs are absorbed
    std::vector<SymmetryCandidate> candidates;    // one at the first frame of every run but the first
};

// min_run_frames >= 1. A frame is symmetric when theta_dif stays under the threshold within
// agreement_half_window_frames either side; then runs shorter than min_run_frames are
// absorbed into their neighbours, shortest first; finally each switch moves back to where
// theta_dif itself crosses the threshold, then up to backtrack_max_frames to where the change
// begins (the local minimum of theta_dif next to it). Evidence is that frame's theta_dif.
SymmetryAnalysis detect_symmetry(const Eigen::VectorXd& theta_dif_deg, double threshold_deg, std::size_t min_run_frames,
                                 std::size_t agreement_half_window_frames = 0, std::size_t backtrack_max_frames = 0);

// Contact intervals of one foot, in frame order. `height` is the body height in source units.
std::vector<ContactInterval> detect_contacts(const FootTrack& foot, Side side, double fps, double height,
                                             const FootstepParams& params);

// Frames of local minima of `weight_effort` (after smoothing), in frame order.
std::vector<MotionBeat> detect_motion_beats(const Eigen::VectorXd& weight_effort, double fps,
                                            const MotionBeatParams& params);

// Everything fusion consumes. The grid is optional: it only lengthens the minimum symmetry
// run when params.symmetry.min_run_beats > 0.
MotionCandidates detect_candidates(const Motion& motion, const BodyMap& map, const DetectorParams& params = {},
                                   const audio::BeatGrid* grid = nullptr);

// The same from features already computed (the CLI prints both).
MotionCandidates detect_candidates(const MotionFeatures& features, const BodyMap& map, const DetectorParams& params = {},
                                   const audio::BeatGrid* grid = nullptr);

// The symmetry runs detect_candidates uses (same parameters).
SymmetryAnalysis analyse_symmetry(const MotionFeatures& features, const DetectorParams& params = {},
                                  const audio::BeatGrid* grid = nullptr);

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
// What the motion detectors hand to fusion: candidate frames with their evidence.
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/motion/shape_track.h"

namespace choreoseg::motion {

enum class Side { Left, Right };

// A change between symmetric and asymmetric arm motion (paper section 4.2).
struct SymmetryCandidate {
    std::size_t frame = 0;
    bool becomes_symmetric = false;  // true: asymmetric -> symmetric at this frame
    double theta_dif_deg = 0.0;      // |theta_R - theta_L| at the frame
};

// The frame where a foot is about to touch the ground (paper section 4.3).
struct FootstepCandidate {
    std::size_t frame = 0;
    Side foot = Side::Left;
};

// A run of frames [start_frame, end_frame] during which one foot is on the ground.
struct ContactInterval {
    std::size_t start_frame = 0;
    std::size_t end_frame = 0;
    Side foot = Side::Left;
};

// A local minimum of weight effort (Shiratori et al. 2004): a "motion beat".
struct MotionBeat {
    std::size_t frame = 0;
    double weight_effort = 0.0;
};

struct MotionCandidates {
    double fps = 30.0;
    std::size_t frame_count = 0;
    std::vector<SymmetryCandidate> symmetry;  // in frame order
    std::vector<FootstepCandidate> footsteps; // both feet, in frame order
    std::vector<ContactInterval> contacts;
    std::vector<MotionBeat> motion_beats;
    // The body's shape per frame, for fusion's repetition cue (motion/repetition.h), which
    // needs the beat grid on the mocap clock. Empty: that cue is off.
    ShapeTrack shape;
};

}  // namespace choreoseg::motion

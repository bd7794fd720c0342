// SPDX-License-Identifier: GPL-3.0-or-later
// The material a new dance is composed from: segmented takes that share one skeleton, cut
// into primitives that start and end on their own music's beats, each with its length in
// beats, where it came from, and its start and end posture.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/segmentation.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/bvh_pose.h"
#include "choreoseg/motion/candidates.h"
#include "choreoseg/motion/motion.h"
#include "choreoseg/motion/pose_distance.h"
#include "choreoseg/motion/time_warp.h"

namespace choreoseg::fusion {

// One segmented take as read from disk.
struct LibraryDance {
    std::string bvh_path;       // for messages and the plan
    std::string segments_path;  // the `segment` JSON it was cut by
    motion::BvhDocument bvh;
    audio::BeatGrid grid;  // the take's music, audio time
    double offset_s = 0.0;  // audio time of mocap frame 0
    std::vector<Segment> segments;
};

struct LibraryParams {
    // A segment whose length is this close to a whole number of beats is a primitive of that
    // many beats: `segment` rounds lengths to 0.01 beat, and one frame at 40 fps and 130 BPM
    // is already 0.05 beat; a segment further off the grid has no beats to retime by.
    double whole_beat_tolerance_beats = 0.1;
    // Velocities at a primitive's ends are differences over this long: two to three frames
    // at 40-60 fps, short enough to see a pose's own motion, long enough to average jitter.
    double velocity_window_s = 0.05;
    // A segment whose joints move slower than this on average (body heights per second) is
    // the dancer standing, not a primitive: the stand before and after a take. Planned
    // freely, stillness joins stillness at no cost and a plan would stand through the song.
    // 0.05 h/s (8 cm/s at 166 cm) is below any dancing we have and above capture jitter.
    double min_joint_speed_h_per_s = 0.05;
};

struct Primitive {
    std::size_t id = 0;       // index in PrimitiveLibrary::primitives
    std::size_t dance = 0;    // index in PrimitiveLibrary::dances
    std::size_t segment = 0;  // index of its segment in that dance's segment list
    std::size_t start_beat = 0;  // beat index in the take's grid
    std::size_t beats = 0;
    std::vector<double> beat_times_s;  // mocap time of each of its beats (beats + 1 values)
    // AIST++ beat alignment of its own kinematic beats with its own music's beats (0..1), as
    // they will be once retimed to the target tempo (rate_beat_alignment): how much of its
    // motion stops on the beat.
    double beat_alignment = 0.0;
    double mean_joint_speed_h_per_s = 0.0;  // how much it moves: joints' mean speed, body heights/s
    motion::PoseFeature start, end;
};

// A take ready for composing: its positions, body map, decoded poses and foot contacts.
struct DanceMaterial {
    LibraryDance source;
    motion::Motion motion;
    motion::BodyMap map;
    std::unique_ptr<motion::PoseTrack> track;
    std::vector<motion::ContactInterval> contacts;
    double beat_period_s = 0.5;  // median beat period of its music
};

// What the library refuses; what() is one line naming the file(s).
class LibraryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PrimitiveLibrary {
    std::vector<DanceMaterial> dances;
    std::vector<Primitive> primitives;
    std::unique_ptr<motion::BvhPoseCodec> codec;  // of the first take's skeleton
    std::size_t root = 0;                         // root joint (the body map's)
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    double height = 1.0;  // of the first take, source units
    double fps = 30.0;    // of the first take: the output's frame rate

    // Seconds per beat of a take's music around a mocap time.
    double beat_period_s(std::size_t dance, double mocap_time_s) const;
    // The pose of a take at a mocap time (interpolated).
    motion::BvhPose pose(std::size_t dance, double mocap_time_s) const;
};

// Throws LibraryError: no takes ("NAME: empty library: ..."), a skeleton that differs from the
// first take's (naming both BVH files), a body the map cannot resolve, or no segment that
// starts on a beat, lasts whole beats and moves. `name` (the library folder or manifest) is in
// messages.
PrimitiveLibrary build_library(std::vector<LibraryDance> dances, const std::string& name,
                               const LibraryParams& params = {});

// Sets every primitive's beat_alignment as it will be at a target beat period: the
// kinematic-beat window and the score's tolerance are fixed in target seconds, so on the
// take they scale by (take period / target period).
void rate_beat_alignment(PrimitiveLibrary& lib, double target_beat_period_s);

// Empty when the two documents have the same joints (names, parents, channels in order);
// otherwise what differs first, e.g. "joint 5 is Neck here, Head there".
std::string skeleton_difference(const motion::BvhDocument& a, const motion::BvhDocument& b);

}  // namespace choreoseg::fusion

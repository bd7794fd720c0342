// SPDX-License-Identifier: GPL-3.0-or-later
// The body's shape per frame, comparable between any two moments of a take: where the dancer
// is on the floor and which way they face are removed, so a figure danced twice, facing two
// walls, looks the same both times.
#pragma once

#include <Eigen/Core>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

struct ShapeTrack {
    double fps = 30.0;
    // frames x (3 * mapped roles): each mapped role's position relative to their centroid, turned
    // about the up axis so the hip line (left hip -> right hip) points along one fixed
    // horizontal axis, in body heights. Float: it is compared, never integrated.
    Eigen::MatrixXf positions;

    std::size_t frame_count() const { return static_cast<std::size_t>(positions.rows()); }
};

// Every role the map resolves (toes and heels where present) enters, in role order.
ShapeTrack body_shape_track(const Motion& motion, const BodyMap& map);

}  // namespace choreoseg::motion

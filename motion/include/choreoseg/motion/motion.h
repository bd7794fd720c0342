// SPDX-License-Identifier: GPL-3.0-or-later
// One in-memory representation for every mocap input: world positions per frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace choreoseg::motion {

enum class Axis { X = 0, Y = 1, Z = 2 };

struct Motion {
    double fps = 30.0;
    std::vector<std::string> joint_names;  // may be synthetic ("joint_07") for unnamed layouts
    std::vector<int> parents;              // parent index per joint, -1 for roots; empty if unknown
    // frames x (3 * joints): x, y, z of joint j in columns 3j, 3j+1, 3j+2, in source units.
    Eigen::MatrixXd positions;
    Axis up_axis = Axis::Y;
    std::string units = "unknown";  // "mm", "cm", "m", "in", or "unknown"

    std::size_t frame_count() const { return static_cast<std::size_t>(positions.rows()); }
    std::size_t joint_count() const { return joint_names.size(); }
    double duration_s() const { return frame_count() > 0 ? (frame_count() - 1) / fps : 0.0; }
    double time_s(std::size_t frame) const { return static_cast<double>(frame) / fps; }
    Eigen::Vector3d position(std::size_t frame, std::size_t joint) const {
        return positions.block<1, 3>(static_cast<Eigen::Index>(frame), static_cast<Eigen::Index>(3 * joint))
            .transpose();
    }
};

}  // namespace choreoseg::motion

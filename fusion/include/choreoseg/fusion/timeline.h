// SPDX-License-Identifier: GPL-3.0-or-later
// The two clocks of a dance: mocap time (frame / fps) and audio time (mocap time + offset).
#pragma once

#include <cstddef>

namespace choreoseg::fusion {

struct Timeline {
    double fps = 30.0;
    std::size_t frame_count = 0;
    double offset_s = 0.0;  // audio time of mocap frame 0

    double mocap_time_s(std::size_t frame) const { return static_cast<double>(frame) / fps; }
    double audio_time_s(std::size_t frame) const { return mocap_time_s(frame) + offset_s; }
    double to_mocap_s(double audio_time_s) const { return audio_time_s - offset_s; }
    double duration_s() const {
        return frame_count > 0 ? static_cast<double>(frame_count - 1) / fps : 0.0;
    }
    // The frame nearest to a mocap time, clamped into the take.
    std::size_t nearest_frame(double mocap_time_s) const;
    // True when a mocap time lies within the take (half a frame of slack at either end).
    bool contains(double mocap_time_s) const;
};

}  // namespace choreoseg::fusion

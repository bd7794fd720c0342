// SPDX-License-Identifier: GPL-3.0-or-later
// The `config.json` that sits beside a Dance-with-Melody `skeletons.json`:
// {"start_position", "end_position"}, music frame numbers at 25 fps where the choreography
// starts and ends. The skeleton's frames span that stretch of music (the takes were resampled
// to a fixed number of frames per beat: shared/data/dance_with_melody/SOURCES.md), so it gives
// both clocks: the audio time of frame 0 is start / 25 s, and the skeleton runs at
// frames * 25 / (end - start) fps.
#pragma once

#include <optional>
#include <string>

namespace choreoseg::motion {

// Upstream's music frame rate.
inline constexpr double kDwmMusicFps = 25.0;

struct DwmConfig {
    std::string path;
    long start_position = 0;
    long end_position = 0;

    double offset_s() const { return static_cast<double>(start_position) / kDwmMusicFps; }
    // The skeleton clock for a take of `frames` frames spanning [start, end].
    double span_fps(std::size_t frames) const {
        return static_cast<double>(frames) * kDwmMusicFps / static_cast<double>(end_position - start_position);
    }
};

// config.json in the directory of `skeleton_path`, or nullopt when there is none. Throws
// ParseError naming config.json when it is there but malformed (not JSON, a field missing or
// not an integer, start < 0, end <= start).
std::optional<DwmConfig> read_dwm_config_beside(const std::string& skeleton_path);

}  // namespace choreoseg::motion

// SPDX-License-Identifier: GPL-3.0-or-later
// Shape tracks of a dance built from figures, for the repetition tests: each figure is a
// smooth movement of its own, and a dance is figures one after another.
#pragma once

#include <cmath>
#include <string>

#include "choreoseg/motion/shape_track.h"

namespace choreoseg::test {

// `figures`: one letter per figure ("ABCADB"), each `beats_per_figure` beats of
// `frames_per_beat` frames; the same letter is the same movement wherever it is danced.
// Three points move; each letter sets its own frequencies and phases, so no two figures
// share a pose for long.
inline motion::ShapeTrack figure_sequence(const std::string& figures, int beats_per_figure,
                                          int frames_per_beat, double fps = 100.0) {
    constexpr int kPoints = 3;
    const int frames_per_figure = beats_per_figure * frames_per_beat;
    motion::ShapeTrack t;
    t.fps = fps;
    t.positions.resize(static_cast<Eigen::Index>(figures.size()) * frames_per_figure + 1, 3 * kPoints);
    for (Eigen::Index f = 0; f < t.positions.rows(); ++f) {
        const auto k = std::min<std::size_t>(static_cast<std::size_t>(f / frames_per_figure), figures.size() - 1);
        const double phase = static_cast<double>(f - static_cast<Eigen::Index>(k) * frames_per_figure) /
                             frames_per_figure;  // 0..1 through the figure
        const int id = figures[k] - 'A' + 1;
        for (int c = 0; c < 3 * kPoints; ++c)
            t.positions(f, c) = static_cast<float>(
                std::sin(2.0 * M_PI * (phase * (1 + (id * 7 + c * 3) % 5) + 0.37 * id * (c + 1))));
    }
    return t;
}

}  // namespace choreoseg::test

// SPDX-License-Identifier: GPL-3.0-or-later
// Small inputs for the `segment` end-to-end tests: a BVH written by our writer, and WAVs.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "choreoseg/motion/bvh_writer.h"
#include "support/test_support.h"

namespace choreoseg::test {

// A Perfume-named skeleton (every role the body map needs) whose feet step alternately on
// every beat of a 120 bpm grid and whose arms swing; `with_arms=false` leaves the elbows out.
inline motion::BvhDocument stepping_dancer(std::size_t frames, double fps = 50.0,
                                           bool with_arms = true) {
    using motion::Channel;
    motion::BvhDocument d;
    d.frame_time_s = 1.0 / fps;
    auto add = [&](const std::string& name, int parent, double x, double y, double z,
                   bool end = false) {
        motion::BvhJoint j;
        j.name = name;
        j.parent = parent;
        j.offset = {x, y, z};
        j.channels =
            parent < 0
                ? std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                       Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}
                : std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
        j.has_end_site = end;
        j.end_site = {0, -3, 5};
        d.joints.push_back(j);
        return static_cast<int>(d.joints.size() - 1);
    };
    const int hips = add("Hips", -1, 0, 0, 0);
    const int chest = add("Chest", hips, 0, 20, 0);
    add("Head", add("Neck", chest, 0, 30, 0), 0, 10, 0, true);
    if (with_arms) {
        for (int side = 0; side < 2; ++side) {
            const double s = side == 0 ? 1.0 : -1.0;
            const std::string n = side == 0 ? "Left" : "Right";
            const int sh = add(n + "Shoulder", chest, s * 15, 25, 0);
            const int el = add(n + "Elbow", sh, s * 28, 0, 0);
            add(n + "Wrist", el, s * 25, 0, 0, true);
        }
    }
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        const std::string n = side == 0 ? "Left" : "Right";
        const int hip = add(n + "Hip", hips, s * 9, -5, 0);
        const int knee = add(n + "Knee", hip, 0, -40, 0);
        const int ankle = add(n + "Ankle", knee, 0, -40, 0);
        add(n + "Toe", ankle, 0, -5, 12, true);
    }
    d.frames = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames),
                                     static_cast<Eigen::Index>(d.channel_count()));
    const auto col = d.channel_offsets();
    const double beat_s = 0.5;
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / fps;
        const auto r = static_cast<Eigen::Index>(f);
        d.frames(r, 1) = 90.0;
        // One foot lifts (hip flexes) during each beat, alternating: it lands on the next beat.
        const double phase = std::fmod(t, beat_s) / beat_s;
        const int lifted = static_cast<int>(std::floor(t / beat_s)) % 2;
        for (std::size_t j = 0; j < d.joints.size(); ++j) {
            const std::string& n = d.joints[j].name;
            const auto c = static_cast<Eigen::Index>(col[j]);
            if (n == (lifted ? "RightHip" : "LeftHip"))
                d.frames(r, c + 1) = -35.0 * std::sin(M_PI * phase);
            if (n == (lifted ? "RightKnee" : "LeftKnee"))
                d.frames(r, c + 1) = 50.0 * std::sin(M_PI * phase);
            if (n == "LeftElbow") d.frames(r, c) = 60.0 + 40.0 * std::sin(2 * M_PI * t / 4.0);
            if (n == "RightElbow") d.frames(r, c) = -(60.0 + 40.0 * std::sin(2 * M_PI * t / 8.0));
        }
    }
    return d;
}

inline void write_bvh_file(const std::filesystem::path& p, const motion::BvhDocument& d) {
    std::ofstream out(p);
    motion::write_bvh(d, out);
}

// 16-bit mono PCM WAV; `clicks_bpm` > 0 puts a decaying noise-burst click on every beat from
// first_beat_s (accented every 4th), 0 writes silence.
inline void write_click_wav(const std::filesystem::path& p, double seconds, double clicks_bpm,
                            double first_beat_s = 0.0, int rate = 22050) {
    const auto n = static_cast<std::size_t>(seconds * rate);
    std::vector<float> pcm(n, 0.0f);
    std::uint32_t seed = 12345;
    if (clicks_bpm > 0) {
        const double period = 60.0 / clicks_bpm;
        for (int k = 0;; ++k) {
            const double t0 = first_beat_s + k * period;
            if (t0 >= seconds) break;
            const double amp = (k % 4 == 0) ? 20000.0 : 11000.0;
            const auto s0 = static_cast<std::size_t>(t0 * rate);
            for (std::size_t i = 0; i < static_cast<std::size_t>(0.06 * rate) && s0 + i < n; ++i) {
                seed = seed * 1664525u + 1013904223u;
                const double noise = static_cast<double>(seed >> 8) / 8388608.0 - 1.0;
                const double env = std::exp(-static_cast<double>(i) / (0.012 * rate));
                pcm[s0 + i] = static_cast<float>(
                    amp / 32767.0 * env * (0.6 * noise + 0.4 * std::sin(2 * M_PI * 180.0 * i / rate)));
            }
        }
    }
    write_wav_pcm16(p, pcm, rate);
}

}  // namespace choreoseg::test

// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/dancer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "gen/arm_phrases.h"
#include "gen/leg_ik.h"
#include "gen/skeleton.h"
#include "gen/smooth_bump.h"

namespace choreoseg::gen {

namespace {
constexpr double kMinFps = 30.0;
constexpr double kMaxFps = 120.0;

// Fractional dance beat at time t (beat k at beat_s[k]); nullopt outside the dance.
std::optional<double> beat_position(const std::vector<double>& beat_s, double t) {
    if (t < beat_s.front() || t >= beat_s.back()) return std::nullopt;
    const auto it = std::upper_bound(beat_s.begin(), beat_s.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - beat_s.begin()) - 1;
    return static_cast<double>(k) + (t - beat_s[k]) / (beat_s[k + 1] - beat_s[k]);
}

class FrameWriter {
  public:
    FrameWriter(motion::BvhDocument& doc, Eigen::Index row, double quantum)
        : doc_(doc), row_(row), offsets_(doc.channel_offsets()), quantum_(quantum) {}
    void rotation(int joint, const EulerZxyDeg& e) {
        // Skeleton joints list rotations as Z, X, Y after any positions.
        const std::size_t c = offsets_[static_cast<std::size_t>(joint)] + (joint == kHips ? 3 : 0);
        set(c, e.z);
        set(c + 1, e.x);
        set(c + 2, e.y);
    }
    void root_position(const Eigen::Vector3d& p) {
        for (int i = 0; i < 3; ++i) set(offsets_[0] + static_cast<std::size_t>(i), p[i]);
    }

  private:
    void set(std::size_t col, double v) {
        double q = std::round(v / quantum_) * quantum_;
        if (q == 0.0) q = 0.0;  // no "-0" in the file
        doc_.frames(row_, static_cast<Eigen::Index>(col)) = q;
    }
    motion::BvhDocument& doc_;
    Eigen::Index row_;
    std::vector<std::size_t> offsets_;
    double quantum_;
};
}  // namespace

DanceTake render_dance(const Choreography& c, const std::vector<double>& beat_s, double duration_s,
                       const DanceOptions& opt) {
    if (opt.fps < kMinFps || opt.fps > kMaxFps)
        throw std::invalid_argument("fps must be within 30..120");
    if (beat_s.size() != static_cast<std::size_t>(c.total_beats) + 1)
        throw std::invalid_argument("need one beat time per dance beat, end included");
    if (beat_s.front() < 0.0 || beat_s.back() > duration_s)
        throw std::invalid_argument("the dance's beats do not fit in the take");
    const BodyDims& dims = body_dims();

    DanceTake take;
    take.bvh = make_skeleton();
    take.bvh.frame_time_s = 1.0 / opt.fps;
    const auto frames = static_cast<Eigen::Index>(std::floor(duration_s * opt.fps + 1e-9)) + 1;
    take.bvh.frames =
        Eigen::MatrixXd::Zero(frames, static_cast<Eigen::Index>(take.bvh.channel_count()));
    take.steps = plan_steps(c, beat_s, opt.feet);
    take.symmetric.assign(static_cast<std::size_t>(frames), true);
    take.primitive.assign(static_cast<std::size_t>(frames), -1);

    for (Eigen::Index f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / opt.fps;
        FrameWriter w(take.bvh, f, opt.channel_quantum);
        const std::optional<double> b = beat_position(beat_s, t);

        ArmsPose arms = arms_pose(ArmPhrase::rest, 0.0);
        double groove = 0.0;  // 0 on each beat, 1 between beats
        if (b) {
            groove = bump(*b - std::floor(*b));
            const auto it =
                std::find_if(c.primitives.begin(), c.primitives.end(), [&](const Primitive& p) {
                    return *b >= p.start_beat && *b < p.start_beat + p.beats;
                });
            const Primitive& p = *it;
            arms = arms_pose(p.arms, *b - p.start_beat);
            take.symmetric[static_cast<std::size_t>(f)] = is_symmetric(p.arms);
            take.primitive[static_cast<std::size_t>(f)] =
                static_cast<int>(it - c.primitives.begin());
        }

        const Eigen::Vector3d root(hip_sway(take.steps, t, opt.feet),
                                   opt.hips_height_cm + opt.bounce_cm * groove, 0.0);
        w.root_position(root);
        w.rotation(kHips, {});
        w.rotation(kSpine, {0.0, opt.spine_bounce_deg * groove, 0.0});
        w.rotation(kChest, {});
        w.rotation(kNeck, {});
        w.rotation(kHead, {0.0, -opt.spine_bounce_deg * groove, 0.0});  // eyes stay level

        // Spine lean tilts the shoulders; the arms are posed relative to the chest, so
        // a symmetric pose stays symmetric.
        const ArmRotations left = arm_rotations(arms.left, true);
        const ArmRotations right = arm_rotations(arms.right, false);
        w.rotation(kLeftShoulder, {});
        w.rotation(kLeftArm, left.arm);
        w.rotation(kLeftForeArm, left.fore_arm);
        w.rotation(kLeftHand, {});
        w.rotation(kRightShoulder, {});
        w.rotation(kRightArm, right.arm);
        w.rotation(kRightForeArm, right.fore_arm);
        w.rotation(kRightHand, {});

        for (Foot foot : {Foot::left, Foot::right}) {
            const double side = foot == Foot::left ? 1.0 : -1.0;
            const Eigen::Vector3d hip =
                root + Eigen::Vector3d(side * dims.hip_half_width_cm, -dims.hip_drop_cm, 0.0);
            const Eigen::Vector3d ankle =
                ankle_position(take.steps, foot, t, opt.feet, dims.ankle_height_cm);
            const LegRotations leg = solve_leg(ankle - hip, dims.thigh_cm, dims.shin_cm);
            const int base = foot == Foot::left ? kLeftUpLeg : kRightUpLeg;
            w.rotation(base, leg.up_leg);
            w.rotation(base + 1, leg.knee);
            w.rotation(base + 2, leg.foot);
            w.rotation(base + 3, {});
        }
    }
    return take;
}

}  // namespace choreoseg::gen

// SPDX-License-Identifier: GPL-3.0-or-later
#include <stdexcept>
#include <string>

#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/motion/parse_error.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/run_segmentation.h"

namespace choreoseg::pipeline {

namespace {
// Two frames make one frame step: the least any feature, detector or the segmenter can work with.
constexpr std::size_t kMinTakeFrames = 2;
}  // namespace

motion::LoadedMocap load_take(const MocapSource& s) {
    if (s.format != motion::kAutoMocapFormat && !motion::find_mocap_reader(s.format))
        throw UsageError("--mocap-format", "unknown format " + s.format);
    motion::LoadedMocap m;
    try {
        m = motion::load_mocap(s.path, s.format, s.fps);
    } catch (const motion::ParseError& e) {
        throw InputError(e.what());
    }
    if (m.motion.frame_count() < kMinTakeFrames)
        throw InputError(s.path + ": the take has " + std::to_string(m.motion.frame_count()) +
                         " frame(s); its motion needs at least " + std::to_string(kMinTakeFrames));
    return m;
}

motion::BodyMap resolve_take_body_map(const MocapSource& s, const motion::Motion& m) {
    motion::BodyMapOverrides overrides;
    if (!s.body_profile.empty()) overrides = motion::read_body_profile(s.body_profile);
    overrides.source = "--joint";
    for (const auto& spec : s.joints) {
        try {
            motion::add_joint_override(overrides, spec);
        } catch (const std::invalid_argument& e) {
            throw UsageError("--joint", e.what());
        }
    }
    try {
        return motion::resolve_body_map(m, overrides);
    } catch (const motion::BodyMapError& e) {
        throw InputError(s.path + ": " + e.what());
    }
}

TakeDescription describe_take(const std::string& path, const motion::LoadedMocap& take) {
    TakeDescription d;
    d.path = path;
    d.format = take.format;
    d.frames = take.motion.frame_count();
    d.fps = take.motion.fps;
    d.fps_source = take.fps_source;
    if (take.dwm_config) d.config = take.dwm_config->path;
    return d;
}

ReadTake read_take(const MocapSource& source, const motion::FeatureParams& features) {
    require_readable_file(source.path);
    ReadTake t;
    t.take = load_take(source);
    t.body_map = resolve_take_body_map(source, t.take.motion);
    t.description = describe_take(source.path, t.take);
    t.features = motion::compute_features(t.take.motion, t.body_map, features);
    return t;
}

DetectedTake detect_take(const MocapSource& source, const motion::DetectorParams& detectors) {
    DetectedTake t;
    t.detectors = detectors;
    t.read = read_take(source, t.detectors.features);
    t.candidates = motion::detect_candidates(t.read.features, t.read.body_map, t.detectors);
    t.symmetry = motion::analyse_symmetry(t.read.features, t.detectors);
    return t;
}

}  // namespace choreoseg::pipeline

// SPDX-License-Identifier: GPL-3.0-or-later
// What a segmentation run is asked to do: the take, where its beat grid comes from, how the
// two clocks meet, the method and its tunables. Plain values; the command line fills one
// from its flags (tools/choreoseg/segment_request_cli.h), batch from a manifest row.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/fusion/method.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/motion/detectors.h"

namespace choreoseg::pipeline {

// Where the take comes from and how to read its body.
struct MocapSource {
    std::string path;
    std::string format = "auto";      // "auto" or a name from motion::mocap_readers()
    std::optional<double> fps;        // overrides the file's frame rate
    std::vector<std::string> joints;  // ROLE=NAME overrides
    std::string body_profile;         // JSON file or a built-in profile name
};

// Which grid the take is segmented on.
enum class GridChoice {
    Default,  // the heard or hand-built one when given, else the one seen in the motion
    Heard,    // the heard one: needs `audio` or `grid_file`
    Motion,   // the dancer's, laid on the audio clock at the offset
};

struct SegmentRequest {
    MocapSource mocap;
    // The beat grid: heard in `audio`, read from `grid_file` (a beats JSON), or built by hand
    // from `bpm` and `first_beat_s` when neither is given.
    std::string audio;
    std::string grid_file;
    audio::Tracker tracker = audio::Tracker::Choreoseg;  // for `audio`
    std::optional<double> bpm;  // with audio: the tempo to hold; without: the hand grid's
    double first_beat_s = 0.0;  // hand grid: a beat that starts an 8-count
    std::optional<double> first_downbeat_s;
    std::optional<int> meter;  // beats per bar; the hand grid takes 4 when absent
    // How `audio` is heard beyond the fields above: the tempo range and the tracker's
    // tunables (the `beats` flags), and the peak envelope a report draws (envelope_step_s).
    // Its bpm, meter, first_downbeat_s and tracker are not read: the fields above set them,
    // since the hand-built and file grids take them too.
    audio::AnalysisOptions hearing;
    GridChoice grid_from = GridChoice::Default;
    // The audio time of mocap frame 0 (or the centre of its search). Absent: a
    // Dance-with-Melody config.json beside the take gives it, else 0.
    std::optional<double> offset_s;
    bool auto_offset = false;
    double offset_range_s = 30.0;  // a take rarely starts later than that
    // With `audio`: where the dancer keeps the music's beat at half or double the heard tempo,
    // hear it again at the dancer's; where the dancer follows it, count the 8-counts from the
    // dancer's count one. Choreographic units live on the dancer's count, and the dancer's bar
    // phase is the better guess (docs/soundtrack-accuracy.md). A --bpm or --first-downbeat
    // given by hand wins over the dancer, and the dancer's tempo must lie in the tempo range.
    bool count_with_dancer = true;
    fusion::Method method = fusion::Method::Okada;
    fusion::SegmentParams params;
    motion::DetectorParams detectors;  // how features and candidates are found in the take
    std::string boundary_model_file;  // replaces params.boundary_model when given
    // Receives each warning as it arises (the result keeps them too), so a command can show
    // it at once, before an error that may follow.
    std::function<void(const std::string&)> on_warning;
};

}  // namespace choreoseg::pipeline

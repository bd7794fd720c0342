// SPDX-License-Identifier: GPL-3.0-or-later
// `segment --clips DIR`: each segment as its own take, in the input's own format (BVH, or
// Dance-with-Melody JSON in the input's schema), plus DIR/clips.csv indexing them.
// Names: <take>_<NNN>_<beat>.<ext>, NNN the segment's index (from 000), <beat> its start
// beat (grid index) or "offbeat"; <take> is the file's stem, or for a Dance-with-Melody
// skeletons.json its folder's name. A run replaces DIR/clips.csv and removes the clips the
// replaced index listed that this run did not write again (and nothing else), so DIR never
// holds clips of two runs.
#pragma once

#include <string>

#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::cli {

inline constexpr const char* kClipIndexName = "clips.csv";

// Header of clips.csv; `sources` are the cues of the boundary the clip starts at, joined by
// "+" (empty for a clip that starts with the take).
inline constexpr const char* kClipIndexHeader = "clip,segment,start_s,end_s,start_frame,end_frame,beats,sources";

// Writes the clips and their index into `dir` (created when missing). Throws InputError.
void write_segment_clips(const std::string& dir, const pipeline::SegmentResult& result);

}  // namespace choreoseg::cli

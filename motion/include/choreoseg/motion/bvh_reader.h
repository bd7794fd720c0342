// SPDX-License-Identifier: GPL-3.0-or-later
// Reads BVH as real exporters write it: any rotation order per joint, 0-6 channels on any
// joint, several ROOTs, End Sites present or absent, CRLF or LF, tabs, "Frames:<TAB>",
// ".0083" and scientific notation, names with ':'.
#pragma once

#include <string>
#include <string_view>

#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

// Throws ParseError ("PATH:LINE: problem") for a file that cannot be opened or is malformed:
// truncated hierarchy or motion, a frame with too few or too many values, an unknown
// channel, a non-finite value, a frame time that is not positive, a frame count that lies.
BvhDocument read_bvh(const std::string& path);

// The same, from text already in memory; name_for_errors stands in for the path.
BvhDocument parse_bvh(std::string_view text, const std::string& name_for_errors);

}  // namespace choreoseg::motion

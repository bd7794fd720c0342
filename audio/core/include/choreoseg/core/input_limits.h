// SPDX-License-Identifier: GPL-3.0-or-later
// How big an input the readers accept, in one place (docs/limits.md has the table). Each
// limit is checked before memory is allocated for what it bounds, so a lying header or a
// file given by mistake is refused with a one-line error naming it, not an out-of-memory.
// Part of the core because every reader's module (audio, motion, fusion, the CLI) links
// the core; it is header-only.
#pragma once

#include <cstddef>
#include <cstdint>

namespace choreoseg {

struct InputLimits {
    // A mocap text file (BVH, Dance-with-Melody JSON) larger than this is refused before it
    // is read: parsing holds the text, the values and the positions, about 4x the file at
    // peak. 1 GiB is an hour of a 100-joint capture at 120 fps; --max-mocap-mb raises it.
    std::uint64_t max_mocap_file_bytes = std::uint64_t{1} << 30;
    // A line of a line-based text file (BVH) longer than this is refused while reading,
    // after at most this many bytes of it: the widest frame line of a real skeleton
    // (a few hundred joints x 6 channels x ~12 characters) is under 30 kB. JSON has no
    // line structure and is exempt (Dance-with-Melody files are one line of megabytes).
    std::size_t max_line_bytes = std::size_t{1} << 20;
    // JSON nested deeper than this is refused before parsing: the Dance-with-Melody layout
    // needs 3 levels, and each level costs the parser a heap allocation.
    int max_json_depth = 64;
    // A JSON document the commands read (a beats grid, a segment result, a synth library
    // entry) larger than this is refused before it is read: the grid of a day-long take at
    // 200 bpm is about 5 MB, and the parser holds about 10x the text.
    std::uint64_t max_json_document_bytes = std::uint64_t{64} << 20;
    // Audio whose header declares a longer duration is refused before decoding: a dance
    // is minutes long, and decoding a day of audio would take hours, not seconds.
    double max_audio_duration_s = 24.0 * 3600.0;
};

// The limits every reader applies: the defaults above unless the command line changed
// them (once, at startup, before any reader runs).
inline InputLimits& input_limits() {
    static InputLimits limits;
    return limits;
}

}  // namespace choreoseg

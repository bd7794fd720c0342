// SPDX-License-Identifier: GPL-3.0-or-later
// The text form of a learned linear score (one weight per named feature) shared by the fitted
// decisions (tempo level, bar phase): a line "MAGIC VERSION", a line "name NAME", then one
// line "FEATURE WEIGHT" per feature, in any order, each exactly once; '#' starts a comment.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::audio {

struct LinearWeights {
    std::string name;             // the file's "name" line, else the source's name
    std::vector<double> weights;  // in the order of the feature names asked for
};

// Throws DecodeError "SOURCE:LINE: problem" (or "SOURCE: problem" for a missing part);
// `what` names the kind of file in messages ("tempo model").
LinearWeights parse_linear_weights(const std::string& text, const std::string& source,
                                   std::string_view magic, std::string_view version,
                                   std::span<const std::string_view> feature_names, const std::string& what);

// The file's text; throws DecodeError "PATH: cannot read the WHAT".
std::string read_weights_file(const std::string& path, const std::string& what);

}  // namespace choreoseg::audio

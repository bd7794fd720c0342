// SPDX-License-Identifier: GPL-3.0-or-later
// Every flag either changes the result or is refused: a flag given where it would change
// nothing (e.g. --first-beat with --audio, a tunable of another method, segmentation
// settings beside --segments) stops the command with exit 2 and the reason, so a user never
// believes a setting took effect when it did not. One table for segment, report, plot and
// batch, so the same combination is refused the same way everywhere.
#pragma once

#include <CLI/CLI.hpp>

namespace choreoseg::cli {

// Throws CLI::ValidationError naming the first flag of `cmd` that was given but would be
// ignored, and why. Call it first in the subcommand's parse callback.
void refuse_ignored_flags(const CLI::App& cmd);

}  // namespace choreoseg::cli

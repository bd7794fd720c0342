// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg-gen` subcommands: music-corpus, music, sample. Exit codes as the main CLI:
// 0 ok, 1 cannot write / bad input, 2 usage.
#pragma once

namespace choreoseg::gen {

int gen_main(int argc, const char* const* argv);

}  // namespace choreoseg::gen

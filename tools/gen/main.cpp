// SPDX-License-Identifier: GPL-3.0-or-later
// choreoseg-gen: writes the committed sample (dance + song + truth) and synthetic corpora.
#include "gen/gen_cli.h"

int main(int argc, char** argv) { return choreoseg::gen::gen_main(argc, argv); }

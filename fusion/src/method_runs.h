// SPDX-License-Identifier: GPL-3.0-or-later
// The methods' implementations, one file each (method_NAME.cpp), as method_table() names them.
#pragma once

#include <vector>

#include "choreoseg/fusion/method.h"

namespace choreoseg::fusion {

std::vector<Candidate> run_okada(const MethodInput& in, Segmentation& out);
std::vector<Candidate> run_beats8(const MethodInput& in, Segmentation& out);
std::vector<Candidate> run_beats4(const MethodInput& in, Segmentation& out);
std::vector<Candidate> run_symmetry(const MethodInput& in, Segmentation& out);
std::vector<Candidate> run_footsteps(const MethodInput& in, Segmentation& out);
std::vector<Candidate> run_shiratori(const MethodInput& in, Segmentation& out);

}  // namespace choreoseg::fusion

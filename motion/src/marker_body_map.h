// SPDX-License-Identifier: GPL-3.0-or-later
// Body roles from optical marker labels (Vicon Plug-in Gait and its variants), for marker
// captures such as C3D files, whose points are skin markers rather than joints.
#pragma once

#include "choreoseg/motion/body_map.h"

namespace choreoseg::motion {

// Fills the roles still unmapped whose marker is present, found_by "marker". Labels are
// matched whole and case-insensitively after a subject prefix ("vskvsk2:LELB" is LELB).
void resolve_by_marker_labels(const Motion& motion, BodyMap& map);

}  // namespace choreoseg::motion

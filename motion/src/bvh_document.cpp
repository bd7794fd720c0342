// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/bvh_document.h"

namespace choreoseg::motion {

const char* channel_name(Channel c) {
    switch (c) {
        case Channel::Xposition: return "Xposition";
        case Channel::Yposition: return "Yposition";
        case Channel::Zposition: return "Zposition";
        case Channel::Xrotation: return "Xrotation";
        case Channel::Yrotation: return "Yrotation";
        case Channel::Zrotation: return "Zrotation";
    }
    return "?";
}

std::size_t BvhDocument::channel_count() const {
    std::size_t n = 0;
    for (const auto& j : joints) n += j.channels.size();
    return n;
}

std::vector<std::size_t> BvhDocument::channel_offsets() const {
    std::vector<std::size_t> off;
    off.reserve(joints.size());
    std::size_t n = 0;
    for (const auto& j : joints) {
        off.push_back(n);
        n += j.channels.size();
    }
    return off;
}

}  // namespace choreoseg::motion

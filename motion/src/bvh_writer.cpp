// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/bvh_writer.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace choreoseg::motion {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

void check(const BvhDocument& doc) {
    if (doc.joints.empty()) throw std::invalid_argument("BVH document has no joints");
    for (std::size_t i = 0; i < doc.joints.size(); ++i) {
        const int p = doc.joints[i].parent;
        if (p >= static_cast<int>(i)) throw std::invalid_argument("BVH joint listed before its parent");
    }
    if (static_cast<std::size_t>(doc.frames.cols()) != doc.channel_count() && doc.frames.rows() > 0)
        throw std::invalid_argument("BVH frame width does not match the channel count");
    if (!(doc.frame_time_s > 0.0)) throw std::invalid_argument("BVH frame time must be positive");
}

void write_joint(const BvhDocument& doc, std::size_t i, int depth, std::ostream& out, std::vector<std::size_t>& order) {
    order.push_back(i);
    const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
    const BvhJoint& j = doc.joints[i];
    out << ind << (j.parent < 0 ? "ROOT " : "JOINT ") << j.name << "\n" << ind << "{\n";
    out << ind << "  OFFSET " << vec(j.offset) << "\n";
    out << ind << "  CHANNELS " << j.channels.size();
    for (Channel c : j.channels) out << ' ' << channel_name(c);
    out << "\n";
    for (std::size_t k = i + 1; k < doc.joints.size(); ++k)
        if (doc.joints[k].parent == static_cast<int>(i)) write_joint(doc, k, depth + 1, out, order);
    if (j.has_end_site) {
        out << ind << "  End Site\n" << ind << "  {\n";
        out << ind << "    OFFSET " << vec(j.end_site) << "\n" << ind << "  }\n";
    }
    out << ind << "}\n";
}

}  // namespace

void write_bvh(const BvhDocument& doc, std::ostream& out) {
    check(doc);
    out << "HIERARCHY\n";
    // The file lists joints depth-first; a document may hold them in another parent-first
    // order, so the frame columns are written in the order the hierarchy was.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < doc.joints.size(); ++i)
        if (doc.joints[i].parent < 0) write_joint(doc, i, 0, out, order);
    const std::vector<std::size_t> first = doc.channel_offsets();
    std::vector<Eigen::Index> columns;
    for (std::size_t j : order)
        for (std::size_t c = 0; c < doc.joints[j].channels.size(); ++c)
            columns.push_back(static_cast<Eigen::Index>(first[j] + c));
    out << "MOTION\nFrames: " << doc.frames.rows() << "\nFrame Time: " << num(doc.frame_time_s) << "\n";
    std::string line;
    for (Eigen::Index f = 0; f < doc.frames.rows(); ++f) {
        line.clear();
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (c) line += ' ';
            line += num(doc.frames(f, columns[c]));
        }
        line += '\n';
        out << line;
    }
    if (!out) throw std::runtime_error("writing BVH failed");
}

}  // namespace choreoseg::motion

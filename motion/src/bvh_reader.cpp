// SPDX-License-Identifier: GPL-3.0-or-later
// A hand-written scanner rather than a stream parser: the MOTION section is most of a BVH
// file and must parse at >= 100 MB/s, so numbers are read in place with std::from_chars.
#include "choreoseg/motion/bvh_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "text_file.h"
#include "choreoseg/core/quote_input.h"

namespace choreoseg::motion {

namespace {

// Deeper nesting than any skeleton has; bounds recursion on hostile input.
constexpr int kMaxJointDepth = 512;
// A value count a BVH joint can have (3 positions + 3 rotations).
constexpr std::size_t kMaxChannelsPerJoint = 6;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string quoted(std::string_view s) { return quote_input(s); }

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

std::optional<Channel> parse_channel(std::string_view s) {
    static constexpr Channel kAll[] = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                       Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
    for (Channel c : kAll)
        if (iequals(s, channel_name(c))) return c;
    return std::nullopt;
}

// Parses one number at [p, end); returns the end of it, or nullptr when it is not a number.
const char* parse_number(const char* p, const char* end, double& out) {
    if (p < end && *p == '+') ++p;  // from_chars refuses a leading '+', some exporters write it
    const auto [ptr, ec] = std::from_chars(p, end, out, std::chars_format::general);
    if (ec == std::errc::result_out_of_range) {
        out = HUGE_VAL;  // reported as non-finite by the caller
        return ptr;
    }
    if (ec != std::errc()) return nullptr;
    return ptr;
}

class BvhParser {
public:
    BvhParser(std::string_view text, const std::string& name) : name_(name) {
        p_ = text.data();
        end_ = p_ + text.size();
        if (text.size() >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;  // UTF-8 BOM
    }

    BvhDocument parse() {
        BvhDocument doc;
        const std::string_view first = token();
        if (!iequals(first, "HIERARCHY"))
            fail(first.empty() ? "empty file, expected HIERARCHY" : "expected HIERARCHY, found " + quoted(first));
        for (;;) {
            const std::string_view t = token();
            if (t.empty()) fail("file ends inside HIERARCHY: no MOTION section");
            if (iequals(t, "ROOT")) {
                parse_joint(doc, -1, 0);
            } else if (iequals(t, "MOTION")) {
                break;
            } else {
                fail("expected ROOT or MOTION, found " + quoted(t));
            }
        }
        if (doc.joints.empty()) fail("MOTION before any ROOT: the hierarchy has no joints");
        parse_motion(doc);
        return doc;
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { throw ParseError(name_, line_, problem); }
    [[noreturn]] void fail_at(std::size_t line, const std::string& problem) const {
        throw ParseError(name_, line, problem);
    }

    void skip_space_and_newlines() {
        while (p_ < end_) {
            if (*p_ == '\n') {
                ++line_;
            } else if (!is_space(*p_)) {
                return;
            }
            ++p_;
        }
    }

    // The next whitespace-separated word; empty at end of input.
    std::string_view token() {
        skip_space_and_newlines();
        const char* s = p_;
        while (p_ < end_ && !is_space(*p_) && *p_ != '\n') ++p_;
        return {s, static_cast<std::size_t>(p_ - s)};
    }

    // The rest of the current line, trimmed; the newline itself is left for the scanner.
    std::string_view rest_of_line() {
        while (p_ < end_ && is_space(*p_)) ++p_;
        const char* s = p_;
        while (p_ < end_ && *p_ != '\n') ++p_;
        const char* e = p_;
        while (e > s && is_space(e[-1])) --e;
        return {s, static_cast<std::size_t>(e - s)};
    }

    double number(const char* what) {
        const std::string_view t = token();
        if (t.empty()) fail(std::string("file ends where ") + what + " was expected");
        double v = 0.0;
        const char* e = parse_number(t.data(), t.data() + t.size(), v);
        if (!e || e != t.data() + t.size()) fail(std::string("expected ") + what + ", found " + quoted(t));
        if (!std::isfinite(v)) fail(std::string(what) + " is not finite: " + quoted(t));
        return v;
    }

    long long integer(const char* what) {
        const std::string_view t = token();
        if (t.empty()) fail(std::string("file ends where ") + what + " was expected");
        long long v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size())
            fail(std::string("expected ") + what + " (an integer), found " + quoted(t));
        return v;
    }

    void expect(std::string_view want, const std::string& context) {
        const std::string_view t = token();
        if (t != want)
            fail("expected '" + std::string(want) + "' " + context + ", found " +
                 (t.empty() ? std::string("end of file") : quoted(t)));
    }

    Eigen::Vector3d offset() {
        const double x = number("an OFFSET value");
        const double y = number("an OFFSET value");
        const double z = number("an OFFSET value");
        return {x, y, z};
    }

    void parse_joint(BvhDocument& doc, int parent, int depth) {
        if (depth > kMaxJointDepth) fail("joints nested deeper than " + std::to_string(kMaxJointDepth));
        std::string_view name = rest_of_line();
        bool brace_on_name_line = false;
        if (!name.empty() && name.back() == '{') {
            brace_on_name_line = true;
            name.remove_suffix(1);
            while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
        }
        if (name.empty()) fail("joint without a name");
        const std::size_t index = doc.joints.size();
        doc.joints.emplace_back();
        doc.joints[index].name = std::string(name);
        doc.joints[index].parent = parent;
        const std::string context = "in joint " + quoted(name);
        if (!brace_on_name_line) expect("{", "after joint " + quoted(name));
        bool seen_channels = false;
        for (;;) {
            const std::string_view t = token();
            if (t.empty()) fail("file ends " + context + ": missing '}'");
            if (t == "}") return;
            if (iequals(t, "OFFSET")) {
                doc.joints[index].offset = offset();
            } else if (iequals(t, "CHANNELS")) {
                if (seen_channels) fail("second CHANNELS line " + context);
                seen_channels = true;
                const long long n = integer("a channel count");
                if (n < 0 || n > static_cast<long long>(kMaxChannelsPerJoint))
                    fail("CHANNELS count " + std::to_string(n) + " " + context + " is outside 0..6");
                for (long long k = 0; k < n; ++k) {
                    const std::string_view c = token();
                    const auto ch = parse_channel(c);
                    if (!ch) {
                        if (c.empty()) fail("file ends inside CHANNELS " + context);
                        fail("unknown channel " + quoted(c) + " " + context + " (CHANNELS declares " +
                             std::to_string(n) + ")");
                    }
                    doc.joints[index].channels.push_back(*ch);
                }
            } else if (iequals(t, "JOINT")) {
                parse_joint(doc, static_cast<int>(index), depth + 1);
            } else if (iequals(t, "End")) {
                expect("Site", "after 'End'");
                expect("{", "after 'End Site'");
                expect("OFFSET", "in End Site");
                doc.joints[index].end_site = offset();
                doc.joints[index].has_end_site = true;
                expect("}", "closing End Site");
            } else {
                fail("unexpected " + quoted(t) + " " + context);
            }
        }
    }

    // "Frames: N" and "Frame Time: T", tolerating tabs and a value glued to the colon.
    std::string_view header_value(std::string_view key) {
        const std::string_view t = token();
        if (t.size() >= key.size() && iequals(t.substr(0, key.size()), key)) {
            if (t.size() > key.size()) return t.substr(key.size());
            return token();
        }
        fail("expected '" + std::string(key) + "', found " + (t.empty() ? std::string("end of file") : quoted(t)));
    }

    void parse_motion(BvhDocument& doc) {
        const std::string_view frames_text = header_value("Frames:");
        const std::size_t frames_line = line_;
        long long declared = 0;
        {
            const auto [ptr, ec] = std::from_chars(frames_text.data(), frames_text.data() + frames_text.size(), declared);
            if (ec != std::errc() || ptr != frames_text.data() + frames_text.size())
                fail("frame count is not an integer: " + quoted(frames_text));
            if (declared < 0) fail("negative frame count " + std::to_string(declared));
        }
        const std::string_view frame_word = token();
        if (!iequals(frame_word, "Frame")) fail("expected 'Frame Time:', found " + quoted(frame_word));
        const std::string_view time_text = header_value("Time:");
        double frame_time = 0.0;
        {
            const char* e = parse_number(time_text.data(), time_text.data() + time_text.size(), frame_time);
            if (!e || e != time_text.data() + time_text.size()) fail("frame time is not a number: " + quoted(time_text));
            if (!std::isfinite(frame_time)) fail("frame time is not finite: " + quoted(time_text));
            if (frame_time <= 0.0) fail("frame time must be positive, found " + quoted(time_text));
        }
        doc.frame_time_s = frame_time;
        const std::string_view trailing = rest_of_line();
        if (!trailing.empty()) fail("unexpected " + quoted(trailing) + " after the frame time");

        const std::size_t width = doc.channel_count();
        std::vector<double> values;
        // Reserve from the declared count, but never more than the bytes left could hold,
        // so a lying header cannot make us allocate terabytes.
        const std::size_t bytes_left = static_cast<std::size_t>(end_ - p_);
        const std::size_t max_frames_possible = width > 0 ? bytes_left / (2 * width) + 1 : 1;
        // A count the rest of the file cannot hold is refused now, not after scanning it:
        // every value takes at least one character and one separator.
        if (width > 0 && static_cast<unsigned long long>(declared) > max_frames_possible)
            fail_at(frames_line, "'Frames:' declares " + std::to_string(declared) + " frames, but the " +
                                     std::to_string(bytes_left) + " bytes after the header hold at most " +
                                     std::to_string(max_frames_possible) + " frames of " + std::to_string(width) +
                                     " values");
        values.reserve(std::min<std::size_t>(static_cast<std::size_t>(declared), max_frames_possible) * width);

        std::size_t frames = 0;
        while (p_ < end_) {
            // Each iteration handles one line, starting just after a '\n'.
            if (*p_ == '\n') {
                ++line_;
                ++p_;
                continue;
            }
            std::size_t count = 0;
            for (;;) {
                while (p_ < end_ && is_space(*p_)) ++p_;
                if (p_ >= end_ || *p_ == '\n') break;
                double v = 0.0;
                const char* e = parse_number(p_, end_, v);
                if (!e || (e < end_ && !is_space(*e) && *e != '\n')) {
                    const char* s = p_;
                    while (p_ < end_ && !is_space(*p_) && *p_ != '\n') ++p_;
                    fail("invalid number " + quoted({s, static_cast<std::size_t>(p_ - s)}) + " in frame " +
                         std::to_string(frames) + ", value " + std::to_string(count + 1));
                }
                if (!std::isfinite(v))
                    fail("non-finite value " + quoted({p_, static_cast<std::size_t>(e - p_)}) + " in frame " +
                         std::to_string(frames) + ", value " + std::to_string(count + 1));
                if (count < width) values.push_back(v);
                ++count;
                p_ = e;
            }
            if (count == 0) continue;  // a blank line (trailing whitespace, CR)
            if (frames >= static_cast<std::size_t>(declared))
                fail("more frames than the " + std::to_string(declared) + " declared by 'Frames:' on line " +
                     std::to_string(frames_line));
            if (count != width)
                fail("frame " + std::to_string(frames) + " has " + std::to_string(count) + " values, expected " +
                     std::to_string(width) + (count < width ? " (short or truncated frame)" : ""));
            ++frames;
        }
        if (frames != static_cast<std::size_t>(declared))
            fail_at(frames_line, "'Frames:' declares " + std::to_string(declared) + " frames but the file holds " +
                                     std::to_string(frames) + " (truncated motion?)");
        doc.frames.resize(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(width));
        if (frames > 0 && width > 0)
            doc.frames = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                values.data(), static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(width));
    }

    std::string name_;
    const char* p_ = nullptr;
    const char* end_ = nullptr;
    std::size_t line_ = 1;
};

}  // namespace

BvhDocument parse_bvh(std::string_view text, const std::string& name_for_errors) {
    return BvhParser(text, name_for_errors).parse();
}

BvhDocument read_bvh(const std::string& path) { return parse_bvh(read_text_file(path), path); }

}  // namespace choreoseg::motion

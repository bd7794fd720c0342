// SPDX-License-Identifier: GPL-3.0-or-later
#include "text_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "choreoseg/core/input_limits.h"
#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

namespace {

std::string mib(std::uint64_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
    return buf;
}

std::string over_size_limit(std::uint64_t size, std::uint64_t limit) {
    return "file is " + mib(size) + ", over the " + mib(limit) +
           " limit for mocap files (raise it with --max-mocap-mb)";
}

// JSON has no line structure (Dance-with-Melody files are a single line), so the line
// limit applies only to text that does not open with '{' or '[' after blanks and a BOM.
bool looks_like_json(const char* p, std::size_t n) {
    std::size_t i = (n >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) ? 3 : 0;
    while (i < n && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n')) ++i;
    return i < n && (p[i] == '{' || p[i] == '[');
}

}  // namespace

std::string read_text_file(const std::string& path) { return read_mocap_file(path, true); }

std::string read_binary_file(const std::string& path) { return read_mocap_file(path, false); }

std::string read_mocap_file(const std::string& path, bool text) {
    const InputLimits& limits = input_limits();
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw ParseError(path, std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw ParseError(path, "is a directory, expected a file");
    if (st.st_size > 0 && static_cast<std::uint64_t>(st.st_size) > limits.max_mocap_file_bytes)
        throw ParseError(path, over_size_limit(static_cast<std::uint64_t>(st.st_size), limits.max_mocap_file_bytes));
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw ParseError(path, std::strerror(errno));
    std::string data;
    // Address space only: pages are touched as the file is read, so a file refused for a
    // long line costs at most that line's limit in memory.
    if (st.st_size > 0) data.reserve(static_cast<std::size_t>(st.st_size));
    char buf[1 << 16];
    std::size_t n = 0;
    bool check_lines = true, first_block = true;
    std::size_t line = 1, line_bytes = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) {
        if (first_block) check_lines = text && !looks_like_json(buf, n);
        first_block = false;
        if (check_lines) {
            for (std::size_t i = 0; i < n;) {
                const void* nl = std::memchr(buf + i, '\n', n - i);
                const std::size_t upto = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - buf) : n;
                line_bytes += upto - i;
                if (line_bytes > limits.max_line_bytes)
                    throw ParseError(path, line, "line longer than " + std::to_string(limits.max_line_bytes) +
                                                     " bytes (the limit for a line of a mocap text file)");
                if (!nl) break;
                ++line;
                line_bytes = 0;
                i = upto + 1;
            }
        }
        if (data.size() + n > limits.max_mocap_file_bytes)  // grew while we read (a pipe, a growing file)
            throw ParseError(path, over_size_limit(data.size() + n, limits.max_mocap_file_bytes));
        data.append(buf, n);
    }
    if (std::ferror(f.get())) throw ParseError(path, std::string("read failed: ") + std::strerror(errno));
    return data;
}

std::string read_file_head(const std::string& path, std::size_t max_bytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw ParseError(path, std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw ParseError(path, "is a directory, expected a file");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw ParseError(path, std::strerror(errno));
    std::string head(max_bytes, '\0');
    head.resize(std::fread(head.data(), 1, max_bytes, f.get()));
    if (std::ferror(f.get())) throw ParseError(path, std::string("read failed: ") + std::strerror(errno));
    return head;
}

}  // namespace choreoseg::motion

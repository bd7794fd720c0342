// SPDX-License-Identifier: GPL-3.0-or-later
#include "text_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

std::string read_text_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw ParseError(path, std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw ParseError(path, "is a directory, expected a file");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw ParseError(path, std::strerror(errno));
    std::string data;
    if (st.st_size > 0) data.reserve(static_cast<std::size_t>(st.st_size));
    char buf[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) data.append(buf, n);
    if (std::ferror(f.get())) throw ParseError(path, std::string("read failed: ") + std::strerror(errno));
    return data;
}

}  // namespace choreoseg::motion

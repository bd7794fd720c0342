// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/cli_common.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace choreoseg::cli {

void require_readable_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw InputError(path + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, expected a file");
    if (::access(path.c_str(), R_OK) != 0) throw InputError(path + ": " + std::strerror(errno));
}

void write_output(const std::string& path, const std::string& content) {
    if (path.empty() || path == "-") {
        std::cout << content << std::flush;
        if (!std::cout) throw InputError("<stdout>: write failed");
        return;
    }
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string hidden_name = ".";
    hidden_name += target.filename().string();
    hidden_name += ".tmp.XXXXXX";
    std::string tmpl = (dir / hidden_name).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw InputError(path + ": cannot create output: " + std::strerror(errno));
    auto fail = [&](const char* what) {
        const std::string err = std::strerror(errno);
        ::close(fd);
        ::unlink(tmpl.c_str());
        throw InputError(path + ": " + what + ": " + err);
    };
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("write failed");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    // mkstemp creates 0600; results are ordinary files the user and group may read.
    if (::fchmod(fd, 0644) != 0) fail("chmod failed");
    if (::fsync(fd) != 0) fail("fsync failed");
    if (::close(fd) != 0) {
        ::unlink(tmpl.c_str());
        throw InputError(path + ": close failed: " + std::strerror(errno));
    }
    if (::rename(tmpl.c_str(), path.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        throw InputError(path + ": cannot rename output into place: " + err);
    }
}

int not_built_yet(const std::string& command, int issue) {
    std::cerr << "choreoseg " << command << ": not built yet (tracked in issue " << issue
              << "); no result was produced\n";
    return kExitInputError;
}

}  // namespace choreoseg::cli

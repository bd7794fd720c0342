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

namespace {

// A chain of symbolic links longer than this is a loop (the kernel's own limit is 40).
constexpr int kMaxSymlinkHops = 40;

// The path a write to `path` lands on: symbolic links followed to their (possibly not yet
// existing) target, so replacing the result never replaces the link itself.
std::string follow_symlinks(const std::string& path) {
    namespace fs = std::filesystem;
    fs::path at(path);
    for (int hop = 0; hop < kMaxSymlinkHops; ++hop) {
        struct stat st {};
        if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return at.string();
        std::error_code ec;
        const fs::path link = fs::read_symlink(at, ec);
        if (ec) throw InputError(path + ": cannot read symbolic link: " + ec.message());
        at = link.is_absolute() ? link : at.parent_path() / link;
    }
    throw InputError(path + ": too many levels of symbolic links");
}

void write_all(int fd, const std::string& content, const std::function<void(const char*)>& fail) {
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
}

// Devices and FIFOs are written in place: renaming over them would replace the device node
// or the pipe (and leave its reader waiting) with an ordinary file.
void write_in_place(const std::string& shown, const std::string& target, const std::string& content) {
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(shown + ": cannot open output: " + std::strerror(errno));
    write_all(fd, content, [&](const char* what) {
        const std::string err = std::strerror(errno);
        ::close(fd);
        throw InputError(shown + ": " + what + ": " + err);
    });
    if (::close(fd) != 0) throw InputError(shown + ": close failed: " + std::strerror(errno));
}

void replace_atomically(const std::string& shown, const std::string& target, const std::string& content) {
    namespace fs = std::filesystem;
    const fs::path target_path(target);
    const fs::path dir = target_path.has_parent_path() ? target_path.parent_path() : fs::path(".");
    std::string hidden_name = ".";
    hidden_name += target_path.filename().string();
    hidden_name += ".tmp.XXXXXX";
    std::string tmpl = (dir / hidden_name).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw InputError(shown + ": cannot create output: " + std::strerror(errno));
    auto fail = [&](const char* what) {
        const std::string err = std::strerror(errno);
        ::close(fd);
        ::unlink(tmpl.c_str());
        throw InputError(shown + ": " + what + ": " + err);
    };
    write_all(fd, content, fail);
    // mkstemp creates 0600; results are ordinary files the user and group may read.
    if (::fchmod(fd, 0644) != 0) fail("chmod failed");
    if (::fsync(fd) != 0) fail("fsync failed");
    if (::close(fd) != 0) {
        ::unlink(tmpl.c_str());
        throw InputError(shown + ": close failed: " + std::strerror(errno));
    }
    if (::rename(tmpl.c_str(), target.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        throw InputError(shown + ": cannot rename output into place: " + err);
    }
}

}  // namespace

void write_output(const std::string& path, const std::string& content) {
    if (path.empty() || path == "-") {
        std::cout << content << std::flush;
        if (!std::cout) throw InputError("<stdout>: write failed");
        return;
    }
    const std::string target = follow_symlinks(path);
    struct stat st {};
    if (::stat(target.c_str(), &st) != 0) {
        if (errno != ENOENT) throw InputError(path + ": " + std::strerror(errno));
        replace_atomically(path, target, content);
        return;
    }
    if (S_ISREG(st.st_mode)) return replace_atomically(path, target, content);
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, expected an output file");
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode))
        return write_in_place(path, target, content);
    throw InputError(path + ": is neither a regular file, a device nor a FIFO; not replaced");
}

int not_built_yet(const std::string& command, int issue) {
    std::cerr << "choreoseg " << command << ": not built yet (tracked in issue " << issue
              << "); no result was produced\n";
    return kExitInputError;
}

}  // namespace choreoseg::cli

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_stderr.h"

#include <unistd.h>

#include <cerrno>

namespace choreoseg::cli::batch {

namespace {
int dup_stderr() {
    const int fd = ::dup(STDERR_FILENO);
    return fd >= 0 ? fd : STDERR_FILENO;
}
}  // namespace

SavedStderr::SavedStderr() : fd_(dup_stderr()), buf_(fd_), stream_(&buf_) {}

SavedStderr::~SavedStderr() {
    stream_.flush();
    if (fd_ != STDERR_FILENO) ::close(fd_);
}

SavedStderr::Buf::int_type SavedStderr::Buf::overflow(int_type c) {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize SavedStderr::Buf::xsputn(const char* s, std::streamsize n) {
    std::streamsize done = 0;
    while (done < n) {
        const ssize_t w = ::write(fd_, s + done, static_cast<std::size_t>(n - done));
        if (w < 0) {
            if (errno == EINTR) continue;
            break;
        }
        done += w;
    }
    return done;
}

}  // namespace choreoseg::cli::batch

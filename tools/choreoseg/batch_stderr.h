// SPDX-License-Identifier: GPL-3.0-or-later
// The batch's own handle on stderr. The audio decoder mutes file descriptor 2 while
// libsndfile reads (dup2 of /dev/null, process-wide), which on several threads would swallow
// progress lines and can leave fd 2 muted; a duplicate taken before any item runs is not
// affected by that.
#pragma once

#include <ostream>
#include <streambuf>

namespace choreoseg::cli::batch {

class SavedStderr {
public:
    SavedStderr();  // dup(2); falls back to fd 2 itself when dup fails
    ~SavedStderr();
    SavedStderr(const SavedStderr&) = delete;
    SavedStderr& operator=(const SavedStderr&) = delete;

    std::ostream& stream() { return stream_; }
    int fd() const { return fd_; }

private:
    class Buf : public std::streambuf {
    public:
        explicit Buf(int fd) : fd_(fd) {}

    protected:
        int_type overflow(int_type c) override;
        std::streamsize xsputn(const char* s, std::streamsize n) override;

    private:
        int fd_;
    };
    int fd_;
    Buf buf_;
    std::ostream stream_;
};

}  // namespace choreoseg::cli::batch

// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/pipeline_error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace choreoseg::pipeline {

void require_readable_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, expected a file");
    if (::access(path.c_str(), R_OK) != 0) throw InputError(path + ": " + std::strerror(errno));
}

}  // namespace choreoseg::pipeline

// SPDX-License-Identifier: Apache-2.0
// The stat behind core::notRegularFile.
#include "base/core/regular_file.h"

#include <sys/stat.h>

namespace rangefinder::core {

std::optional<std::string> notRegularFile(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode))
        return std::nullopt; // missing or unreadable: the open that follows says which
    if (S_ISDIR(st.st_mode))
        return "is a directory";
    if (S_ISFIFO(st.st_mode))
        return "is a FIFO, not a regular file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
        return "is a device, not a regular file";
    return "is a socket, not a regular file";
}

} // namespace rangefinder::core

// SPDX-License-Identifier: Apache-2.0
// A move-only file descriptor that closes itself through the syscall seam.
#pragma once

#include <utility>

#include "drivers/sys/sys.h"

namespace rangefinder::drivers {

class UniqueFd {
public:
    UniqueFd() = default;
    UniqueFd(Sys& sys, int fd) : sys_(&sys), fd_(fd) {}
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    UniqueFd(UniqueFd&& other) noexcept : sys_(other.sys_), fd_(std::exchange(other.fd_, -1)) {}
    UniqueFd& operator=(UniqueFd&& other) noexcept {
        if (this != &other) {
            reset();
            sys_ = other.sys_;
            fd_ = std::exchange(other.fd_, -1);
        }
        return *this;
    }
    ~UniqueFd() { reset(); }

    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    explicit operator bool() const { return valid(); }

    void reset() {
        if (fd_ >= 0 && sys_)
            sys_->close(fd_);
        fd_ = -1;
    }
    int release() { return std::exchange(fd_, -1); }

private:
    Sys* sys_ = nullptr;
    int fd_ = -1;
};

} // namespace rangefinder::drivers

// SPDX-License-Identifier: Apache-2.0
// The syscall seam of the drivers: open/close/ioctl/mmap/poll/read/write behind one interface.
#pragma once

#include <cstddef>

#include <poll.h>
#include <sys/types.h>

namespace rangefinder::drivers {

// Drivers make every system call through a Sys, so tests can script a device (refusals,
// ENOSPC at STREAMON, ENODEV mid-stream, ...) and the kernel rig proves the real one.
// Each call behaves like the libc function: -1 (or MAP_FAILED) and errno on failure.
class Sys {
public:
    virtual ~Sys() = default;

    virtual int open(const char* path, int flags) = 0;
    virtual int close(int fd) = 0;
    virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
    virtual void* mmap(void* addr, std::size_t length, int prot, int flags, int fd,
                       off_t offset) = 0;
    virtual int munmap(void* addr, std::size_t length) = 0;
    virtual int poll(struct pollfd* fds, nfds_t count, int timeoutMs) = 0;
    virtual ssize_t read(int fd, void* buffer, std::size_t size) = 0;
    virtual ssize_t write(int fd, const void* buffer, std::size_t size) = 0;

    // The process' real system calls (ioctl restarted on EINTR).
    static Sys& real();
};

} // namespace rangefinder::drivers

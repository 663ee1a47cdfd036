// SPDX-License-Identifier: Apache-2.0
// rig_notify_sink: the service manager's end of sd_notify for a daemon run without systemd:
// prints each datagram on NOTIFY_SOCKET ("READY=1", "WATCHDOG=1", "STATUS=...") with its time.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include <CLI/CLI.hpp>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

int main(int argc, char** argv) {
    std::string path;
    CLI::App app{"Receives sd_notify datagrams on a Unix socket and prints one line each: "
                 "CLOCK_MONOTONIC seconds, then the message with newlines as spaces."};
    app.add_option("socket", path, "the socket to create (give it to the daemon as NOTIFY_SOCKET)")
        ->required();
    CLI11_PARSE(app, argc, argv);

    const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (fd < 0 || path.size() >= sizeof addr.sun_path) {
        std::fprintf(stderr, "rig_notify_sink: %s: cannot create the socket\n", path.c_str());
        return 1;
    }
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    unlink(path.c_str());
    if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
        std::fprintf(stderr, "rig_notify_sink: bind %s: %s\n", path.c_str(), std::strerror(errno));
        return 1;
    }
    std::signal(SIGTERM, [](int) { _exit(0); });
    char buf[4096];
    for (;;) {
        const ssize_t n = recv(fd, buf, sizeof buf - 1, 0);
        if (n < 0)
            continue;
        for (ssize_t i = 0; i < n; ++i)
            if (buf[i] == '\n')
                buf[i] = ' ';
        buf[n] = '\0';
        timespec ts{};
        clock_gettime(CLOCK_MONOTONIC, &ts);
        std::printf("%lld.%06ld %s\n", static_cast<long long>(ts.tv_sec), ts.tv_nsec / 1000, buf);
        std::fflush(stdout);
    }
}

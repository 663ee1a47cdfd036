// SPDX-License-Identifier: Apache-2.0
// Client side of the control socket: connect, send the request, wait for "ok".
#include "drivers/gpio/control_socket.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <grp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include "base/core/errno_text.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {
namespace {

// "mode 0660, owner group 'rangefinder'" of the socket file, for a permission message.
std::string describeAccess(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        return {};
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", st.st_mode & 07777);
    std::string groupName = std::to_string(st.st_gid);
    std::array<char, 1024> buffer{};
    struct group entry {};
    struct group* found = nullptr;
    if (::getgrgid_r(st.st_gid, &entry, buffer.data(), buffer.size(), &found) == 0 && found)
        groupName = std::string("'") + found->gr_name + "'";
    return std::string(" (mode ") + mode + ", group " + groupName + ")";
}

PressError error(PressError::Kind kind, std::string message) {
    return {kind, std::move(message)};
}

} // namespace

std::string defaultControlSocketPath() {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
    if (const char* dirs = std::getenv("RUNTIME_DIRECTORY"); dirs && *dirs) {
        const std::string_view all(dirs);
        return std::string(all.substr(0, all.find(':'))) + "/control.sock";
    }
    return "/run/rangefinder/control.sock";
}

std::string_view requestFor(PressKind kind) {
    return kind == PressKind::Long ? "long" : "press";
}

std::optional<PressKind> parseRequest(std::string_view message) {
    if (message.size() > kMaxRequestBytes)
        return std::nullopt;
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
        message.remove_suffix(1);
    if (message == "press")
        return PressKind::Short;
    if (message == "long")
        return PressKind::Long;
    return std::nullopt;
}

tl::expected<void, PressError> sendPress(const std::string& path, PressKind kind,
                                         std::chrono::milliseconds timeout) {
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (path.empty() || path.size() >= sizeof addr.sun_path)
        return tl::unexpected(error(PressError::Kind::Failed,
                                    "control socket path '" + path + "' is empty or too long"));
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);

    UniqueFd sock(Sys::real(), ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0));
    if (!sock)
        return tl::unexpected(
            error(PressError::Kind::Failed, std::string("socket: ") + core::errnoText(errno)));
    if (::connect(sock.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        const int e = errno;
        switch (e) {
        case ENOENT:
            return tl::unexpected(error(PressError::Kind::NoDaemon,
                                        "no daemon listening: " + path +
                                            " does not exist (is rangefinderd running?)"));
        case ECONNREFUSED:
            return tl::unexpected(
                error(PressError::Kind::NoDaemon,
                      "no daemon listening on " + path + " (connection refused: a stale socket)"));
        case EACCES:
        case EPERM:
            return tl::unexpected(error(PressError::Kind::Denied,
                                        "permission denied on " + path + describeAccess(path) +
                                            ": only members of the service's group may press"));
        default:
            return tl::unexpected(error(PressError::Kind::Failed,
                                        "cannot connect to " + path + ": " + core::errnoText(e)));
        }
    }
    const std::string_view request = requestFor(kind);
    if (::send(sock.get(), request.data(), request.size(), MSG_NOSIGNAL) < 0)
        return tl::unexpected(error(PressError::Kind::NoAnswer,
                                    "sending to " + path + ": " + core::errnoText(errno)));
    pollfd p{sock.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (ready <= 0)
        return tl::unexpected(
            error(PressError::Kind::NoAnswer, "the daemon on " + path + " did not answer within " +
                                                  std::to_string(timeout.count()) + " ms"));
    std::array<char, 128> reply{};
    const ssize_t n = ::recv(sock.get(), reply.data(), reply.size(), 0);
    if (n <= 0)
        return tl::unexpected(error(PressError::Kind::NoAnswer,
                                    "the daemon on " + path + " closed without answering"));
    const std::string_view answer(reply.data(), static_cast<std::size_t>(n));
    if (answer != kAck)
        return tl::unexpected(error(PressError::Kind::Refused,
                                    "the daemon on " + path + " answered: " + std::string(answer)));
    return {};
}

} // namespace rangefinder::drivers

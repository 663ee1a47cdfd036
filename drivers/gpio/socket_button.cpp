// SPDX-License-Identifier: Apache-2.0
// SocketButton: binds the control socket with its mode, accepts clients, turns requests into edges.
#include "drivers/gpio/socket_button.h"

#include <array>
#include <cerrno>
#include <cstring>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"

namespace rangefinder::drivers {
namespace {

bool toAddress(const std::string& path, sockaddr_un& addr) {
    addr = {};
    addr.sun_family = AF_UNIX;
    if (path.empty() || path.size() >= sizeof addr.sun_path)
        return false;
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    return true;
}

DeviceError errnoError(const std::string& what) {
    return deviceError(errno, what + ": " + core::errnoText(errno));
}

// Whether a daemon answers on an existing socket file (ECONNREFUSED = stale file).
bool someoneListens(const sockaddr_un& addr) {
    UniqueFd probe(Sys::real(), ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0));
    return probe &&
           ::connect(probe.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
}

std::string peerOf(int fd) {
    ucred cred{};
    socklen_t len = sizeof cred;
    if (::getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cred, &len) != 0)
        return "unknown peer";
    return "pid " + std::to_string(cred.pid) + " uid " + std::to_string(cred.uid);
}

} // namespace

SocketButton::SocketButton(SocketButtonConfig config) : config_(std::move(config)) {}

SocketButton::~SocketButton() {
    close();
}

void SocketButton::close() {
    clients_.clear();
    if (!listen_)
        return;
    listen_.reset();
    // Only our own file: a newer daemon may have replaced it.
    struct stat st {};
    if (::lstat(config_.path.c_str(), &st) == 0 && st.st_dev == dev_ && st.st_ino == inode_)
        ::unlink(config_.path.c_str());
}

tl::expected<void, DeviceError> SocketButton::open() {
    close();
    auto fail = [this](DeviceError e) -> tl::expected<void, DeviceError> {
        e.message = name() + ": " + e.message;
        log::get(log::Category::Button)->error("{}", e.message);
        return tl::unexpected(std::move(e));
    };
    const std::string temporary = config_.path + "." + std::to_string(::getpid()) + ".new";
    sockaddr_un addr{};
    sockaddr_un tempAddr{};
    if (!toAddress(config_.path, addr) || !toAddress(temporary, tempAddr))
        return fail({DeviceError::Kind::Invalid, ENAMETOOLONG,
                     "the path is empty or longer than a Unix socket address allows"});

    struct stat st {};
    if (::lstat(config_.path.c_str(), &st) == 0) {
        if (!S_ISSOCK(st.st_mode))
            return fail(
                {DeviceError::Kind::Busy, EEXIST, "exists and is not a socket; not replacing it"});
        if (someoneListens(addr))
            return fail(
                {DeviceError::Kind::Busy, EADDRINUSE, "another daemon is already listening on it"});
        log::get(log::Category::Button)->info("{}: replacing a stale socket file", name());
        ::unlink(config_.path.c_str());
    }

    UniqueFd sock(Sys::real(), ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
    if (!sock)
        return fail(errnoError("socket"));
    ::unlink(temporary.c_str());
    if (::bind(sock.get(), reinterpret_cast<const sockaddr*>(&tempAddr), sizeof tempAddr) != 0)
        return fail(errnoError("bind " + temporary));
    if (::chmod(temporary.c_str(), config_.mode) != 0 ||
        ::rename(temporary.c_str(), config_.path.c_str()) != 0) {
        const DeviceError why = errnoError("chmod/rename " + temporary);
        ::unlink(temporary.c_str());
        return fail(why);
    }
    if (::listen(sock.get(), 8) != 0 || ::lstat(config_.path.c_str(), &st) != 0) {
        const DeviceError why = errnoError("listen");
        ::unlink(config_.path.c_str());
        return fail(why);
    }
    dev_ = st.st_dev;
    inode_ = st.st_ino;
    listen_ = std::move(sock);
    if (auto r = watch(); !r) {
        close();
        return fail(r.error());
    }
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(config_.mode));
    log::get(log::Category::Button)->info("{}: listening (mode {})", name(), mode);
    return {};
}

tl::expected<void, DeviceError> SocketButton::watch() {
    if (auto r = poller_.open(); !r)
        return r;
    if (auto r = deadline_.open(); !r)
        return r;
    if (auto r = poller_.add(listen_.get()); !r)
        return r;
    return poller_.add(deadline_.fd());
}

void SocketButton::acceptAll(std::chrono::nanoseconds now) {
    while (true) {
        const int fd = ::accept4(listen_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
            if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
                log::get(log::Category::Button)
                    ->warn("{}: accept: {}", name(), core::errnoText(errno));
            if (errno != EINTR)
                return;
            continue;
        }
        if (clients_.size() >= kMaxClients) {
            poller_.remove(clients_.front().fd.get());
            clients_.erase(clients_.begin());
        }
        clients_.push_back({UniqueFd(Sys::real(), fd), now});
        if (!poller_.add(fd))
            log::get(log::Category::Button)->warn("{}: cannot watch a client", name());
    }
}

bool SocketButton::serve(Client& client, std::chrono::nanoseconds now,
                         std::vector<core::ButtonEvent>& out) {
    std::array<char, kMaxRequestBytes> buffer{};
    // MSG_TRUNC: the length of the whole message, so a longer one is not judged by its start.
    const ssize_t n =
        ::recv(client.fd.get(), buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
        return now - client.since >= config_.patience;
    if (n <= 0)
        return true;
    const auto length = static_cast<std::size_t>(n);
    const std::optional<PressKind> kind =
        length <= buffer.size() ? parseRequest({buffer.data(), length}) : std::nullopt;
    std::string reply;
    if (kind) {
        const auto edges = press_.next(*kind, now);
        out.insert(out.end(), edges.begin(), edges.end());
        reply = kAck;
        log::get(log::Category::Button)
            ->info("{}: {} press from {}", name(), requestFor(*kind), peerOf(client.fd.get()));
    } else {
        reply = "error unknown request (send 'press' or 'long')";
        log::get(log::Category::Button)
            ->warn("{}: unknown request from {}", name(), peerOf(client.fd.get()));
    }
    ::send(client.fd.get(), reply.data(), reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    return true;
}

tl::expected<std::vector<core::ButtonEvent>, DeviceError> SocketButton::read() {
    if (!listen_)
        return tl::unexpected(DeviceError{DeviceError::Kind::Failed, 0, name() + ": not open"});
    const std::chrono::nanoseconds now = core::monotonicNow();
    deadline_.consume();
    acceptAll(now);
    std::vector<core::ButtonEvent> out;
    for (auto it = clients_.begin(); it != clients_.end();) {
        if (serve(*it, now, out)) {
            poller_.remove(it->fd.get());
            it = clients_.erase(it);
        } else {
            ++it;
        }
    }
    armForOldest();
    return out;
}

void SocketButton::armForOldest() {
    if (clients_.empty()) {
        deadline_.disarm();
        return;
    }
    // Clients are kept in the order they came, so the first is the first to run out.
    deadline_.armAt(clients_.front().since + config_.patience);
}

} // namespace rangefinder::drivers

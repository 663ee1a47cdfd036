// SPDX-License-Identifier: Apache-2.0
// Fuzzes the control-socket request parser, alone and as the daemon's SocketButton serves it.
#include <optional>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "base/log/log.h"
#include "drivers/gpio/socket_button.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/unit/drivers/gpio/socket_test_support.h"

using namespace rangefinder;

namespace {

// A listening SocketButton in a directory of its own, for the whole run.
struct Daemon {
    drivers::testing_support::TempDir dir;
    drivers::SocketButton button{{.path = dir.file("control.sock")}};
    Daemon() {
        if (!button.open())
            fuzz::broken("cannot open the control socket");
    }
};

// Sends one message as `rangefinder press` would and serves it; the reply, or nullopt when
// the daemon closed without one.
std::optional<std::string> exchange(Daemon& daemon, std::string_view message) {
    const int client = drivers::testing_support::connectedClient(daemon.dir.file("control.sock"));
    fuzz::check(client >= 0, "cannot connect");
    fuzz::check(::send(client, message.data(), message.size(), 0) ==
                    static_cast<ssize_t>(message.size()),
                "cannot send");
    std::optional<std::string> reply;
    for (int round = 0; round < 100; ++round) {
        pollfd p{daemon.button.fd(), POLLIN, 0};
        if (::poll(&p, 1, 10) == 1)
            fuzz::check(daemon.button.read().has_value(), "the button failed");
        char buffer[256];
        const ssize_t n = ::recv(client, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n >= 0) {
            if (n > 0)
                reply = std::string(buffer, static_cast<std::size_t>(n));
            break;
        }
    }
    ::close(client);
    return reply;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = log::configure(log::Sink::Stderr, "off");
    (void)quiet;
    const std::string_view message = fuzz::text(data, size);
    const auto kind = drivers::parseRequest(message);
    if (kind)
        fuzz::check(message.starts_with(drivers::requestFor(*kind)), "a request not asked for");
    if (size == 0 || size > 4096) // an empty datagram is an orderly close
        return 0;
    static Daemon daemon;
    const auto reply = exchange(daemon, message);
    if (!reply)
        fuzz::broken("no answer to a request");
    // A press is acknowledged exactly when the parser takes the whole message.
    fuzz::check((*reply == drivers::kAck) == kind.has_value(), "answered '" + *reply + "'");
    fuzz::check(kind || reply->starts_with("error "), "answered '" + *reply + "'");
    return 0;
}

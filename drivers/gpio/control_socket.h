// SPDX-License-Identifier: Apache-2.0
// The control socket protocol shared by `rangefinder press` (client) and SocketButton (daemon).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "drivers/gpio/synthetic_press.h"

namespace rangefinder::drivers {

// One SOCK_SEQPACKET connection per press: the client sends "press" or "long", the daemon
// answers "ok" (or "error <why>") and closes. Access is the socket file's mode (0660):
// connecting needs write permission, so only the service's group can press.
inline constexpr std::string_view kAck = "ok";
// The longest request the daemon reads; a longer message is no request, whatever its start.
inline constexpr std::size_t kMaxRequestBytes = 64;

// $RUNTIME_DIRECTORY/control.sock under systemd (RuntimeDirectory=rangefinder), else
// /run/rangefinder/control.sock, where the service's socket is for a client in a shell.
std::string defaultControlSocketPath();

std::string_view requestFor(PressKind kind);
// "press" or "long", ignoring trailing newlines; anything else (or longer than
// kMaxRequestBytes) is empty.
std::optional<PressKind> parseRequest(std::string_view message);

struct PressError {
    enum class Kind {
        NoDaemon, // no socket file, or nobody listening on it (ECONNREFUSED)
        Denied,   // EACCES/EPERM: not in the socket's group
        NoAnswer, // connected, but no answer in time
        Refused,  // the daemon answered with an error
        Failed,   // anything else (bad path, ...)
    };
    Kind kind = Kind::Failed;
    std::string message; // names the socket path and the cause
};

// Presses the button of the daemon listening on `path` and waits for its acknowledgement.
tl::expected<void, PressError> sendPress(const std::string& path, PressKind kind,
                                         std::chrono::milliseconds timeout);

} // namespace rangefinder::drivers

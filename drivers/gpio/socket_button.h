// SPDX-License-Identifier: Apache-2.0
// SocketButton: presses sent by `rangefinder press` over the daemon's control socket.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <sys/types.h>

#include "drivers/gpio/button.h"
#include "drivers/gpio/control_socket.h"
#include "drivers/gpio/poller.h"
#include "drivers/gpio/synthetic_press.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {

inline constexpr std::size_t kMaxClients = 16;
inline constexpr std::chrono::milliseconds kClientPatience{2000};

struct SocketButtonConfig {
    std::string path = defaultControlSocketPath();
    mode_t mode = 0660; // connecting needs write permission: owner and group only
    // A client that has not sent its request this long after connecting is dropped, by a
    // timer of its own (no other traffic needed).
    std::chrono::milliseconds patience = kClientPatience;
};

// Listens on a SOCK_SEQPACKET socket created with `mode` from the start (bound under a
// temporary name, chmod-ed, then renamed into place, so it is never reachable with a looser
// mode). Each "press"/"long" becomes a Pressed/Released pair (SyntheticPress) and is
// acknowledged. A stale socket file left by a crashed daemon is replaced; a live one is an
// error. fd() is an epoll set of the listening socket, the clients not yet served (at most
// kMaxClients: a new one pushes out the oldest) and a timer armed at the oldest client's
// deadline, so an idle client is dropped on time although nothing else happens.
class SocketButton final : public Button {
public:
    explicit SocketButton(SocketButtonConfig config = {});
    ~SocketButton() override; // removes the socket file it created
    SocketButton(const SocketButton&) = delete;
    SocketButton& operator=(const SocketButton&) = delete;

    std::string name() const override { return "socket " + config_.path; }
    tl::expected<void, DeviceError> open() override;
    int fd() const override { return listen_ ? poller_.fd() : -1; }
    tl::expected<std::vector<core::ButtonEvent>, DeviceError> read() override;

private:
    struct Client {
        UniqueFd fd;
        std::chrono::nanoseconds since;
    };
    // The epoll set of the listening socket and the deadline timer.
    tl::expected<void, DeviceError> watch();
    void acceptAll(std::chrono::nanoseconds now);
    // True when the client is done with (served, gone or too slow).
    bool serve(Client& client, std::chrono::nanoseconds now, std::vector<core::ButtonEvent>& out);
    void close();
    void armForOldest();

    SocketButtonConfig config_;
    UniqueFd listen_;
    Poller poller_;
    DeadlineTimer deadline_;
    std::vector<Client> clients_;
    SyntheticPress press_;
    dev_t dev_ = 0;
    ino_t inode_ = 0;
};

} // namespace rangefinder::drivers

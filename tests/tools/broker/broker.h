// SPDX-License-Identifier: Apache-2.0
// A real Mosquitto for the tests: loopback ports it picks, a password file, an ACL and TLS
// with a CA and server certificates it makes with openssl; started and stopped by the test.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tests/unit/support/child_process.h"

namespace rangefinder::test {

struct BrokerUser {
    std::string name, password;
};

// "admin" may read and write everything; every other user may write only
// rangefinder/<user>/# and homeassistant/sensor/<user>_distance/config (mosquitto's %u).
inline constexpr const char* kAdmin = "admin";
inline constexpr const char* kAdminPassword = "admin-secret";

class Broker {
public:
    // Makes the configuration under `dir`: users (plus admin), the ACL, a CA, a server
    // certificate for 127.0.0.1/localhost, one for "other.example", and a second CA that
    // signed neither. Picks free loopback ports, which stay the same across restarts.
    Broker(std::filesystem::path dir, std::vector<BrokerUser> users);
    ~Broker();

    void start(); // returns once the broker accepts connections (throws after 10 s)
    void stop();  // SIGTERM, waits
    bool running() const { return process_ != nullptr; }

    int port() const { return ports_[0]; }          // plain TCP
    int tlsPort() const { return ports_[1]; }       // TLS, certificate for 127.0.0.1
    int wrongNamePort() const { return ports_[2]; } // TLS, certificate for other.example
    std::filesystem::path socket() const { return dir_ / "broker.sock"; }
    std::filesystem::path ca() const { return dir_ / "ca.pem"; }
    std::filesystem::path otherCa() const { return dir_ / "other-ca.pem"; }
    std::string log() const; // mosquitto's own log

private:
    void makeCertificates() const;
    void writeConfig() const;

    std::filesystem::path dir_;
    std::vector<BrokerUser> users_;
    std::vector<int> ports_;
    std::unique_ptr<ChildProcess> process_;
};

// A loopback TCP port that completes the handshake (the kernel's backlog) and never answers.
class SilentBroker {
public:
    SilentBroker();
    ~SilentBroker();
    SilentBroker(const SilentBroker&) = delete;
    SilentBroker& operator=(const SilentBroker&) = delete;
    int port() const { return port_; }
    // The connections made to it so far (each accepted and held open, still unanswered): a
    // client's tries, for a test to wait on rather than sleep.
    int connections();

private:
    int fd_ = -1;
    int port_ = 0;
    std::vector<int> held_;
};

// A free loopback TCP port (bound and released: another process may take it, rarely).
int freeLoopbackPort();

// Runs `command` with /bin/sh; throws with its output when it fails.
void runShell(const std::string& command);

} // namespace rangefinder::test

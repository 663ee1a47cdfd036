// SPDX-License-Identifier: Apache-2.0
// The test broker's files (openssl, mosquitto_passwd), its process and a silent listener.
#include "tests/tools/broker/broker.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

namespace rangefinder::test {
namespace {

using namespace std::chrono_literals;

bool accepts(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    return ok;
}

int listenLoopback(int& port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 64) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        throw std::runtime_error("cannot listen on loopback");
    port = ntohs(a.sin_port);
    return fd;
}

} // namespace

void runShell(const std::string& command) {
    const std::string full = "(" + command + ") 2>&1";
    FILE* p = ::popen(full.c_str(), "r");
    if (!p)
        throw std::runtime_error("popen failed: " + command);
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p))
        output += buf;
    if (::pclose(p) != 0)
        throw std::runtime_error("failed: " + command + "\n" + output);
}

int freeLoopbackPort() {
    int port = 0;
    ::close(listenLoopback(port));
    return port;
}

Broker::Broker(std::filesystem::path dir, std::vector<BrokerUser> users)
    : dir_(std::move(dir)),
      users_(std::move(users)), ports_{freeLoopbackPort(), freeLoopbackPort(), freeLoopbackPort()} {
    std::filesystem::create_directories(dir_);
    makeCertificates();
    writeConfig();
}

Broker::~Broker() {
    stop();
}

void Broker::makeCertificates() const {
    const std::string d = dir_.string();
    std::ofstream(dir_ / "server.ext") << "subjectAltName=IP:127.0.0.1,DNS:localhost\n";
    std::ofstream(dir_ / "other.ext") << "subjectAltName=DNS:other.example\n";
    // EC keys: quick to make. Each server certificate names where it may be used.
    const std::string key = "openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes ";
    const std::string sign = "openssl x509 -req -days 2 -CAcreateserial ";
    runShell("cd '" + d + "' && " + key +
             "-x509 -days 2 -keyout ca.key -out ca.pem -subj /CN=test-ca && " + key +
             "-x509 -days 2 -keyout other-ca.key -out other-ca.pem -subj /CN=other-ca && " + key +
             "-keyout server.key -out server.csr -subj /CN=localhost && " + sign +
             "-in server.csr -CA ca.pem -CAkey ca.key -out server.pem -extfile server.ext && " +
             key + "-keyout other.key -out other.csr -subj /CN=other.example && " + sign +
             "-in other.csr -CA ca.pem -CAkey ca.key -out other.pem -extfile other.ext");
}

void Broker::writeConfig() const {
    const std::filesystem::path pw = dir_ / "passwords";
    std::filesystem::remove(pw);
    std::ofstream(pw).close();
    auto add = [&](const std::string& user, const std::string& password) {
        runShell("mosquitto_passwd -b '" + pw.string() + "' '" + user + "' '" + password + "'");
    };
    add(kAdmin, kAdminPassword);
    for (const BrokerUser& u : users_)
        add(u.name, u.password);
    std::ofstream(dir_ / "acl") << "user " << kAdmin << "\ntopic readwrite #\n\n"
                                << "pattern write rangefinder/%u/#\n"
                                << "pattern write homeassistant/sensor/%u_distance/config\n";
    std::ofstream conf(dir_ / "mosquitto.conf");
    conf << "per_listener_settings false\nallow_anonymous false\n"
         << "password_file " << pw.string() << "\nacl_file " << (dir_ / "acl").string() << "\n"
         << "persistence false\nlog_dest stderr\nlog_type all\nuser root\n"
         << "listener " << ports_[0] << " 127.0.0.1\n"
         << "listener " << ports_[1] << " 127.0.0.1\n"
         << "cafile " << ca().string() << "\ncertfile " << (dir_ / "server.pem").string()
         << "\nkeyfile " << (dir_ / "server.key").string() << "\n"
         << "listener " << ports_[2] << " 127.0.0.1\n"
         << "cafile " << ca().string() << "\ncertfile " << (dir_ / "other.pem").string()
         << "\nkeyfile " << (dir_ / "other.key").string() << "\n"
         << "listener 0 " << socket().string() << "\n";
}

void Broker::start() {
    if (process_)
        return;
    process_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/sbin/mosquitto", "-c", (dir_ / "mosquitto.conf").string()},
        std::vector<std::string>{}, dir_, "mosquitto");
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (!accepts(port()) || !accepts(tlsPort())) {
        if (!process_->running() || std::chrono::steady_clock::now() > until)
            throw std::runtime_error("mosquitto did not start:\n" + log());
        std::this_thread::sleep_for(10ms);
    }
}

void Broker::stop() {
    if (!process_)
        return;
    process_->signal(SIGTERM);
    process_->wait(10s);
    process_.reset();
}

std::string Broker::log() const {
    std::ifstream in(dir_ / "mosquitto.err");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

SilentBroker::SilentBroker() {
    fd_ = listenLoopback(port_);
}

SilentBroker::~SilentBroker() {
    for (const int fd : held_)
        ::close(fd);
    ::close(fd_);
}

int SilentBroker::connections() {
    for (pollfd p{fd_, POLLIN, 0}; ::poll(&p, 1, 0) > 0 && (p.revents & POLLIN); p.revents = 0) {
        const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0)
            break;
        held_.push_back(fd);
    }
    return static_cast<int>(held_.size());
}

} // namespace rangefinder::test

// SPDX-License-Identifier: Apache-2.0
// Resolving the broker and writing the drop-in.
#include "app/telemetry/unit_dropin.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <arpa/inet.h>
#include <netdb.h>

namespace rangefinder::telemetry {
namespace {

bool isV6(const std::string& address) {
    return address.find(':') != std::string::npos;
}

bool isAddress(const std::string& text) {
    unsigned char buf[sizeof(in6_addr)];
    return inet_pton(AF_INET, text.c_str(), buf) == 1 ||
           inet_pton(AF_INET6, text.c_str(), buf) == 1;
}

std::vector<std::string> nameserversOf(const std::string& resolvConf) {
    std::vector<std::string> servers;
    std::ifstream in(resolvConf);
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string key, value;
        if (words >> key >> value && key == "nameserver" && isAddress(value))
            servers.push_back(value);
    }
    return servers;
}

void addUnique(std::vector<std::string>& list, const std::string& item) {
    if (std::find(list.begin(), list.end(), item) == list.end())
        list.push_back(item);
}

} // namespace

tl::expected<BrokerAddresses, std::string> brokerAddresses(const std::string& host,
                                                           const std::string& resolvConf) {
    if (isAddress(host))
        return BrokerAddresses{{host}, {}, false};
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0)
        return tl::unexpected("mqtt.host \"" + host + "\": " + gai_strerror(rc));
    BrokerAddresses b;
    b.resolved = true;
    for (addrinfo* a = found; a; a = a->ai_next) {
        char text[INET6_ADDRSTRLEN] = {};
        const void* raw =
            a->ai_family == AF_INET6
                ? static_cast<const void*>(&reinterpret_cast<sockaddr_in6*>(a->ai_addr)->sin6_addr)
                : &reinterpret_cast<sockaddr_in*>(a->ai_addr)->sin_addr;
        if (inet_ntop(a->ai_family, raw, text, sizeof text))
            addUnique(b.addresses, text);
    }
    freeaddrinfo(found);
    b.nameservers = nameserversOf(resolvConf);
    return b;
}

std::string unitDropIn(const MqttSettings& m, const BrokerAddresses& broker) {
    std::ostringstream out;
    out << "# rangefinderd's network for MQTT, from `rangefinder config --mqtt-unit`: put it in\n"
        << "# /etc/systemd/system/rangefinderd.service.d/mqtt.conf, then systemctl daemon-reload\n"
        << "# and systemctl restart rangefinderd.\n";
    const bool password = !m.username.empty() && m.passwordFile.empty();
    if (!m.socket.empty()) {
        out << "# The broker is the unix socket " << m.socket
            << ": no network at all (the unit's PrivateNetwork=yes stays).\n[Service]\n";
    } else {
        std::vector<std::string> allow = broker.addresses;
        for (const std::string& ns : broker.nameservers)
            addUnique(allow, ns);
        const bool v6 = std::any_of(allow.begin(), allow.end(), isV6);
        const bool v4 = std::any_of(allow.begin(), allow.end(), [](auto& a) { return !isV6(a); });
        if (broker.resolved)
            out << "# " << m.host << " resolved to the addresses below, and the name servers of\n"
                << "# /etc/resolv.conf are allowed to resolve it: make this again when they "
                   "change.\n";
        out << "[Service]\nPrivateNetwork=no\nRestrictAddressFamilies=\nRestrictAddressFamilies=AF_"
               "UNIX"
            << (v4 ? " AF_INET" : "") << (v6 ? " AF_INET6" : "") << "\n";
        for (const std::string& a : allow)
            out << "IPAddressAllow=" << a << "\n";
    }
    if (password)
        out << "LoadCredential=mqtt-password:/etc/rangefinder/mqtt-password\n";
    return out.str();
}

} // namespace rangefinder::telemetry

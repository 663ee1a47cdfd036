// SPDX-License-Identifier: Apache-2.0
// The systemd drop-in that opens the service's network just as far as its broker needs.
#pragma once

#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/telemetry/settings.h"

namespace rangefinder::telemetry {

struct BrokerAddresses {
    std::vector<std::string> addresses;   // the broker's (an address as given, or resolved)
    std::vector<std::string> nameservers; // to resolve a host name at run time; empty for one
    bool resolved = false;                // addresses came from resolving a name
};

// The host as an address, or what it resolves to now and the resolvers of /etc/resolv.conf
// (`resolvConf`). The error names the host.
tl::expected<BrokerAddresses, std::string>
brokerAddresses(const std::string& host, const std::string& resolvConf = "/etc/resolv.conf");

// The drop-in text for /etc/systemd/system/rangefinderd.service.d/mqtt.conf: network only to
// these addresses (IPAddressAllow= over the unit's IPAddressDeny=any) and only the address
// families they use; none at all for a unix socket. With a user and no password file, the
// password comes as the credential mqtt-password from /etc/rangefinder/mqtt-password.
std::string unitDropIn(const MqttSettings& m, const BrokerAddresses& broker);

} // namespace rangefinder::telemetry

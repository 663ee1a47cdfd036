// SPDX-License-Identifier: Apache-2.0
// SHA-256 through nettle (Debian's libnettle, already on every system with GnuTLS).
#include "app/history/sha256.h"

#include <nettle/sha2.h>

namespace rangefinder::history {

std::string sha256Hex(std::string_view text) {
    sha256_ctx ctx{};
    sha256_init(&ctx);
    sha256_update(&ctx, text.size(), reinterpret_cast<const std::uint8_t*>(text.data()));
    std::uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(&ctx, sizeof digest, digest);
    static constexpr char kHex[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(2 * sizeof digest);
    for (std::uint8_t b : digest) {
        hex.push_back(kHex[b >> 4]);
        hex.push_back(kHex[b & 0xf]);
    }
    return hex;
}

} // namespace rangefinder::history

// SPDX-License-Identifier: Apache-2.0
// core::errnoText over the thread-safe strerror_r.
#include "base/core/errno_text.h"

#include <array>
#include <cstring>

namespace rangefinder::core {

std::string errnoText(int error) {
    std::array<char, 256> buffer{};
    // GNU strerror_r (glibc, with _GNU_SOURCE as g++ defines it): returns the text, either a
    // static string or `buffer`, never an error code.
    return ::strerror_r(error, buffer.data(), buffer.size());
}

} // namespace rangefinder::core

// SPDX-License-Identifier: Apache-2.0
// What an errno value means, in words, safe to call from any thread (std::strerror is not).
#pragma once

#include <string>

namespace rangefinder::core {

// The C library's text for `error` ("No such file or directory"; "Unknown error 1234" for a
// value it does not know), as std::strerror gives it, from a buffer of the caller's thread.
std::string errnoText(int error);

} // namespace rangefinder::core

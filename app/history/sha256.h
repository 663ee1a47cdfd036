// SPDX-License-Identifier: Apache-2.0
// SHA-256 of a text as lowercase hex, the key under which a config text is stored once.
#pragma once

#include <string>
#include <string_view>

namespace rangefinder::history {

std::string sha256Hex(std::string_view text);

} // namespace rangefinder::history

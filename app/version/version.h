// SPDX-License-Identifier: Apache-2.0
// The version of rangefinder, from `git describe` at build time (cmake/write_version.cmake).
#pragma once

#include <string_view>

namespace rangefinder {

// "0.1.0" on a release tag, "0.1.0-3-gabc1234" three commits after it.
std::string_view version();

} // namespace rangefinder

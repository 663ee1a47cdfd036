# SPDX-License-Identifier: Apache-2.0
# Category loggers (spdlog) for every part of rangefinder, to stderr or the systemd journal.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(rangefinder_log log.cpp)
rangefinder_expose(rangefinder_log)
target_link_libraries(rangefinder_log PUBLIC spdlog::spdlog PRIVATE PkgConfig::SYSTEMD)

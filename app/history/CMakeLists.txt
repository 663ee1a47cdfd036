# SPDX-License-Identifier: Apache-2.0
# History: the durable SQLite store of every reading (WAL, synchronous=FULL), no other app deps.
find_package(SQLite3 3.40 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)

add_library(rangefinder_history history.cpp history_error.cpp timestamp.cpp sha256.cpp backlog.cpp
            sqlite_handle.cpp history_json.cpp)
rangefinder_expose(rangefinder_history)
target_link_libraries(rangefinder_history PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE SQLite::SQLite3 PkgConfig::NETTLE rangefinder_core)

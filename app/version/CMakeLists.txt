# SPDX-License-Identifier: Apache-2.0
# The version string, regenerated from `git describe` on every build (one small file).
set(RANGEFINDER_VERSION "" CACHE STRING
    "Version to report instead of `git describe` (packagers: the package's version)")
set(version_source ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(rangefinder_version_source
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${version_source}
            -DOVERRIDE=${RANGEFINDER_VERSION} -DFALLBACK=${PROJECT_VERSION}
            -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${version_source}
    COMMENT "rangefinder version from git describe" VERBATIM)
add_library(rangefinder_version STATIC ${version_source})
add_dependencies(rangefinder_version rangefinder_version_source)
rangefinder_expose(rangefinder_version)

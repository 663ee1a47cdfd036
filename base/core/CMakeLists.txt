# SPDX-License-Identifier: Apache-2.0
# core: the vocabulary every layer shares (the monotonic clock, camera sides, pixel formats,
# trigger edges, whether a path is a regular file). No dependencies.
add_library(rangefinder_core clock.cpp regular_file.cpp)
rangefinder_expose(rangefinder_core)

# SPDX-License-Identifier: Apache-2.0
# core: the vocabulary every layer shares (the monotonic clock, camera sides, pixel formats,
# trigger edges, whether a path is a regular file, errno in words). No dependencies.
add_library(rangefinder_core clock.cpp errno_text.cpp regular_file.cpp)
rangefinder_expose(rangefinder_core)

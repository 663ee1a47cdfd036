# SPDX-License-Identifier: Apache-2.0
# core: the vocabulary every layer shares (the monotonic clock, camera sides, pixel formats,
# trigger edges). No dependencies.
add_library(rangefinder_core clock.cpp)
rangefinder_expose(rangefinder_core)

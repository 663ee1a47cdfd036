# SPDX-License-Identifier: Apache-2.0
# The syscall seam every driver goes through, so driver logic is unit-tested with fakes.
add_library(rangefinder_sys sys.cpp)
target_include_directories(rangefinder_sys PUBLIC ${PROJECT_SOURCE_DIR})

# SPDX-License-Identifier: Apache-2.0
# The appliance: the measuring state machine over camera samples, button edges and timers.
add_library(rangefinder_appliance appliance.cpp)
target_include_directories(rangefinder_appliance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_appliance
    PUBLIC rangefinder_ranging rangefinder_ui tl::expected opencv_core
    PRIVATE rangefinder_version)

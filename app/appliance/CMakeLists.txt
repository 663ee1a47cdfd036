# SPDX-License-Identifier: Apache-2.0
# The appliance: the measuring state machine over camera samples, button edges and timers.
# Its settings are a header-only part of their own, so the settings reader (app/config) can
# fill them in without linking the state machine.
add_library(rangefinder_appliance_settings INTERFACE)
rangefinder_expose(rangefinder_appliance_settings HEADERS settings.h)
target_link_libraries(rangefinder_appliance_settings INTERFACE rangefinder_ui)

add_library(rangefinder_appliance appliance.cpp)
rangefinder_expose(rangefinder_appliance)
target_link_libraries(rangefinder_appliance
    PUBLIC rangefinder_appliance_settings rangefinder_core rangefinder_ranging rangefinder_ui
           tl::expected opencv_core
    PRIVATE rangefinder_version)

# SPDX-License-Identifier: Apache-2.0
# Device wiring: the settings -> the camera pair, the trigger sources, the display and where the
# state goes. Shared by both programs (rangefinderd, `rangefinder record`).
add_library(rangefinder_devices devices.cpp)
rangefinder_expose(rangefinder_devices)
target_link_libraries(rangefinder_devices
    PUBLIC rangefinder_config rangefinder_camera rangefinder_gpio rangefinder_lcd
    PRIVATE rangefinder_history)

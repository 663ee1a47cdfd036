# SPDX-License-Identifier: Apache-2.0
# Trigger buttons: the GPIO line through libgpiod 1.6, and keyboard and control-socket stand-ins.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiodcxx)
find_package(tl-expected REQUIRED)

add_library(rangefinder_gpio
    control_socket.cpp debouncer.cpp gpio_button.cpp gpiod_line.cpp keyboard_button.cpp
    poller.cpp socket_button.cpp synthetic_press.cpp)
rangefinder_expose(rangefinder_gpio)
target_link_libraries(rangefinder_gpio
    PUBLIC rangefinder_core rangefinder_sys tl::expected
    PRIVATE rangefinder_log PkgConfig::GPIOD)

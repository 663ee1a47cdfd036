# SPDX-License-Identifier: Apache-2.0
# Unit tests of the buttons: debounce, the GPIO button's wake-ups, the socket and keyboard stand-ins.
foreach(test debouncer synthetic_press gpio_button socket_button control_socket keyboard_button)
    rangefinder_add_gtest(${test}_test SOURCES ${test}_test.cpp LIBS rangefinder_gpio)
endforeach()

# SPDX-License-Identifier: Apache-2.0
# Unit tests of the buttons: debounce, the GPIO button's wake-ups, the socket and keyboard stand-ins.
foreach(test debouncer synthetic_press gpio_button keyboard_button)
    rangefinder_add_gtest(${test}_test SOURCES ${test}_test.cpp LIBS rangefinder_gpio)
endforeach()
# The socket button and its client, each on its own thread in these tests.
foreach(test socket_button control_socket)
    rangefinder_add_gtest(${test}_test SOURCES ${test}_test.cpp LIBS rangefinder_gpio
        LABELS unit_threads)
endforeach()

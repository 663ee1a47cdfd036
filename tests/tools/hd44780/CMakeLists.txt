# SPDX-License-Identifier: Apache-2.0
# The HD44780 emulator (a library the LCD tests use), the fake i2c-dev bus it sits on, and
# hd44780_decode, which the kernel rig feeds with smbus_write trace lines.
add_library(rangefinder_hd44780_emulator hd44780_emulator.cpp smbus_trace.cpp emulated_bus.cpp)
target_link_libraries(rangefinder_hd44780_emulator PUBLIC rangefinder_lcd rangefinder_sys)

add_executable(hd44780_decode hd44780_decode.cpp)
target_link_libraries(hd44780_decode PRIVATE rangefinder_hd44780_emulator rangefinder_ui CLI11::CLI11)

rangefinder_add_gtest(hd44780_emulator_test SOURCES hd44780_emulator_test.cpp
                      LIBS rangefinder_hd44780_emulator)
rangefinder_add_gtest(smbus_trace_test SOURCES smbus_trace_test.cpp
                      LIBS rangefinder_hd44780_emulator)
rangefinder_add_gtest(hd44780_decode_test SOURCES hd44780_decode_test.cpp
                      LIBS rangefinder_hd44780_emulator rangefinder_ui)
target_compile_definitions(hd44780_decode_test PRIVATE
                           HD44780_DECODE="$<TARGET_FILE:hd44780_decode>")
add_dependencies(hd44780_decode_test hd44780_decode)

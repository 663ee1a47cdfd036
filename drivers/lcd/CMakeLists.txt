# SPDX-License-Identifier: Apache-2.0
# Character LCDs: the HD44780 behind a PCF8574 I2C backpack (i2c-dev) and a terminal stand-in.
find_package(tl-expected REQUIRED)

add_library(rangefinder_lcd cells.cpp hd44780_lcd.cpp i2c_dev.cpp sleeper.cpp terminal_display.cpp)
rangefinder_expose(rangefinder_lcd)
target_link_libraries(rangefinder_lcd PUBLIC rangefinder_sys tl::expected PRIVATE rangefinder_core rangefinder_log)

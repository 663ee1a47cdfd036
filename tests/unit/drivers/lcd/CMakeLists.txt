# SPDX-License-Identifier: Apache-2.0
# Unit tests of the LCD drivers: the HD44780 driver on the emulator, cells, the terminal stand-in.
rangefinder_add_gtest(hd44780_lcd_test SOURCES hd44780_lcd_test.cpp
                      LIBS rangefinder_lcd rangefinder_hd44780_emulator)
rangefinder_add_gtest(cells_test SOURCES cells_test.cpp LIBS rangefinder_lcd)
rangefinder_add_gtest(terminal_display_test SOURCES terminal_display_test.cpp LIBS rangefinder_lcd)

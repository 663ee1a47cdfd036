# SPDX-License-Identifier: Apache-2.0
# ui: what the LCD shows and what a press means. Pure: no devices, no other folders.
add_library(rangefinder_ui screens.cpp gestures.cpp glyphs.cpp)
rangefinder_expose(rangefinder_ui)
target_link_libraries(rangefinder_ui PUBLIC rangefinder_core)

# SPDX-License-Identifier: Apache-2.0
# ui: what the LCD shows and what a press means. Pure: no devices, no other folders.
add_library(rangefinder_ui screens.cpp gestures.cpp glyphs.cpp)
target_include_directories(rangefinder_ui PUBLIC ${PROJECT_SOURCE_DIR})

# SPDX-License-Identifier: Apache-2.0
# The stereo scene renderer: synthetic webcam pairs of a red disc for the recorded-frame datasets.
find_package(tl-expected REQUIRED)

add_library(rangefinder_render STATIC camera_model.cpp scene.cpp renderer.cpp)
target_link_libraries(rangefinder_render PUBLIC opencv_core opencv_imgcodecs tl::expected)
# No fused multiply-add contraction: the same seed gives the same bytes on x86 and ARM.
target_compile_options(rangefinder_render PRIVATE -ffp-contract=off)

add_executable(render_stereo_scene render_stereo_scene.cpp)
target_link_libraries(render_stereo_scene PRIVATE rangefinder_render rangefinder_ranging CLI11::CLI11)
target_compile_options(render_stereo_scene PRIVATE -ffp-contract=off)

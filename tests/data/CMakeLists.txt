# SPDX-License-Identifier: Apache-2.0
# Tests on the recorded frames (ctest label data): each experiment's accuracy gate, the
# negatives' status words, the datasets' bookkeeping, the renderer's reproducibility and the
# accuracy table and plot, the calibration gates (issue 7), the image loader against OpenCV's,
# the fused detector against the OpenCV reference on every frame (issue 15), damaged frames
# against the consistency rule (issue 14), the light gates of issue 16 (light_test) and its
# tilt gates, on tilt and mixed (tilt_test). The frames themselves live in the folders next to
# this file.
set(data_libs rangefinder_cli rangefinder_render rangefinder_test_support opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
foreach(unit datasets experiments negatives renderer report calibration codecs consistency
        light tilt)
    rangefinder_add_gtest(data_${unit}_test SOURCES ${unit}_test.cpp LIBS ${data_libs}
                          LABELS data)
    target_compile_definitions(data_${unit}_test PRIVATE
        RENDER_STEREO_SCENE="$<TARGET_FILE:render_stereo_scene>")
    add_dependencies(data_${unit}_test render_stereo_scene)
endforeach()
target_link_libraries(data_consistency_test PRIVATE rangefinder_test_images) # damages JPEGs

# Needs only vision and the image loader, so it cross-builds for arm64 without the CLI.
rangefinder_add_gtest(data_fused_detector_test SOURCES fused_detector_test.cpp
    LIBS rangefinder_vision rangefinder_camera rangefinder_test_support LABELS data)

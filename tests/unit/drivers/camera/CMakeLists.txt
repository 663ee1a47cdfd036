# SPDX-License-Identifier: Apache-2.0
# Unit tests of drivers/camera: the dataset format, and the sources through the Sys seam with
# scripted V4L2 devices.
add_library(rangefinder_fake_v4l2 STATIC fake_v4l2.cpp)
target_include_directories(rangefinder_fake_v4l2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rangefinder_fake_v4l2
    PUBLIC rangefinder_sys GTest::gtest PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

rangefinder_add_gtest(v4l2_camera_test SOURCES v4l2_camera_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2 rangefinder_log)
rangefinder_add_gtest(replay_camera_test SOURCES replay_camera_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2 rangefinder_test_images opencv_imgcodecs)
rangefinder_add_gtest(frame_pairer_test SOURCES frame_pairer_test.cpp LIBS rangefinder_camera
    LABELS unit_threads)
rangefinder_add_gtest(stereo_source_test SOURCES stereo_source_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2 opencv_imgcodecs LABELS unit_threads)
rangefinder_add_gtest(device_path_test SOURCES device_path_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2)
rangefinder_add_gtest(v4l2_controls_test SOURCES v4l2_controls_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2)
rangefinder_add_gtest(mjpeg_decoder_test SOURCES mjpeg_decoder_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2)
rangefinder_add_gtest(frame_convert_test SOURCES frame_convert_test.cpp LIBS rangefinder_camera)
rangefinder_add_gtest(camera_list_test SOURCES camera_list_test.cpp
    LIBS rangefinder_camera rangefinder_fake_v4l2)
rangefinder_add_gtest(libcamera_camera_test SOURCES libcamera_camera_test.cpp
    LIBS rangefinder_camera)
rangefinder_add_gtest(dataset_test SOURCES dataset_test.cpp
    LIBS rangefinder_camera rangefinder_test_support)
rangefinder_add_gtest(image_file_test SOURCES image_file_test.cpp
    LIBS rangefinder_camera rangefinder_test_support rangefinder_test_images opencv_imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
rangefinder_add_gtest(png_codec_test SOURCES png_codec_test.cpp
    LIBS rangefinder_camera PkgConfig::SPNG opencv_imgcodecs)

# Camera drivers: FrameSource implementations (V4L2, libcamera, replay), stereo pairing, datasets.
find_package(tl-expected REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

add_library(rangefinder_camera
    dataset.cpp device_path.cpp v4l2_device.cpp v4l2_controls.cpp mjpeg_decoder.cpp
    v4l2_camera.cpp replay_camera.cpp frame_pairer.cpp stereo_source.cpp frame_convert.cpp
    camera_list.cpp)
target_include_directories(rangefinder_camera PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_camera
    PUBLIC opencv_core tl::expected rangefinder_sys Threads::Threads
    PRIVATE opencv_imgcodecs opencv_imgproc rangefinder_log PkgConfig::TURBOJPEG)

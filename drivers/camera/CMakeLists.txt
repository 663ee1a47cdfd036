# SPDX-License-Identifier: Apache-2.0
# Camera drivers: FrameSource implementations (V4L2, libcamera, replay), stereo pairing, datasets.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

# The libcamera backend (CSI camera modules): AUTO builds it when libcamera-dev is found.
set(RANGEFINDER_WITH_LIBCAMERA AUTO CACHE STRING "Build the libcamera camera backend (AUTO, ON, OFF)")
set_property(CACHE RANGEFINDER_WITH_LIBCAMERA PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${RANGEFINDER_WITH_LIBCAMERA}" with_libcamera)
if(with_libcamera MATCHES "^(ON|YES|TRUE|1)$")
    pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET libcamera)
elseif(with_libcamera STREQUAL "AUTO")
    pkg_check_modules(LIBCAMERA IMPORTED_TARGET libcamera)
elseif(NOT with_libcamera MATCHES "^(OFF|NO|FALSE|0)$")
    message(FATAL_ERROR "RANGEFINDER_WITH_LIBCAMERA is '${RANGEFINDER_WITH_LIBCAMERA}'; use AUTO, ON or OFF")
endif()
if(LIBCAMERA_FOUND)
    message(STATUS "rangefinder: libcamera backend ON (libcamera ${LIBCAMERA_VERSION})")
    set(libcamera_source libcamera_camera.cpp)
else()
    message(STATUS "rangefinder: libcamera backend OFF")
    set(libcamera_source libcamera_unavailable.cpp)
endif()

add_library(rangefinder_camera
    dataset.cpp image_file.cpp png_codec.cpp device_path.cpp v4l2_device.cpp v4l2_controls.cpp
    mjpeg_decoder.cpp
    v4l2_camera.cpp replay_camera.cpp frame_pairer.cpp stereo_source.cpp frame_convert.cpp
    camera_list.cpp reopener.cpp ${libcamera_source})
rangefinder_expose(rangefinder_camera)
target_link_libraries(rangefinder_camera
    PUBLIC rangefinder_core opencv_core tl::expected rangefinder_sys Threads::Threads
    PRIVATE opencv_imgproc rangefinder_log PkgConfig::TURBOJPEG PkgConfig::SPNG)
if(LIBCAMERA_FOUND)
    target_link_libraries(rangefinder_camera PRIVATE PkgConfig::LIBCAMERA)
endif()

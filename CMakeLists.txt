# SPDX-License-Identifier: Apache-2.0
# rangefinder: the top-level build of the stereo rangefinder appliance, its tools and its tests.
cmake_minimum_required(VERSION 3.25)
project(rangefinder VERSION 0.1.0 DESCRIPTION "Handheld stereo rangefinder" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors in the test command and CI (tests/run_all.sh), not in a user's or a
# packager's build, where a newer compiler's new warning must not break the build.
option(RANGEFINDER_WERROR "Treat compiler warnings as errors" OFF)
option(RANGEFINDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RANGEFINDER_TSAN "Build with ThreadSanitizer (the threaded units: ctest -L threads)" OFF)
# The libFuzzer build of tests/fuzz (tests/fuzz/run_fuzzers.sh): clang, every library
# instrumented for coverage and built with ASan and UBSan.
option(RANGEFINDER_FUZZ "Instrument for libFuzzer (clang only; the harnesses of tests/fuzz)" OFF)
option(BUILD_TESTING "Build the tests" ON)
# The package build (debian/rules) leaves the benchmarks out: a packager runs the unit tests.
option(RANGEFINDER_BENCHMARKS "Build the benchmarks (ctest label bench)" ON)

include(GNUInstallDirs)
include(cmake/layers.cmake)
if(BUILD_TESTING)
    enable_testing()
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
                    -Wunused -Woverloaded-virtual -Wformat=2
                    -Wimplicit-fallthrough)
if(RANGEFINDER_WERROR)
    add_compile_options(-Werror)
endif()
if(RANGEFINDER_SANITIZE AND RANGEFINDER_TSAN)
    message(FATAL_ERROR "RANGEFINDER_SANITIZE and RANGEFINDER_TSAN cannot be combined")
endif()
if(RANGEFINDER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(RANGEFINDER_TSAN)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()
if(RANGEFINDER_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR RANGEFINDER_SANITIZE OR RANGEFINDER_TSAN)
        message(FATAL_ERROR "RANGEFINDER_FUZZ needs clang and neither RANGEFINDER_SANITIZE nor _TSAN")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

# Only the OpenCV modules the code uses are linked; no shipped program links imgcodecs (PNG is
# libspng, JPEG TurboJPEG: drivers/camera), only the tests do (tests/CMakeLists.txt).
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc calib3d)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(tl-expected 1.0 REQUIRED)

# Each folder is one library (or program) with its own CMakeLists.txt; a folder that does
# not exist yet is simply not built.
set(RANGEFINDER_FOLDERS
    base/core base/log app/version app/vision app/ranging app/config app/history app/telemetry
    app/appliance ui drivers/sys drivers/camera drivers/gpio drivers/lcd app/devices
    app/cli app/daemon systemd enclosure_cad)
foreach(folder IN LISTS RANGEFINDER_FOLDERS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
        add_subdirectory(${folder})
    endif()
endforeach()

if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
rangefinder_write_links(${PROJECT_BINARY_DIR}/layer_links.txt)

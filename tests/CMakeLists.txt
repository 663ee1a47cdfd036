# SPDX-License-Identifier: Apache-2.0
# The test tree: unit tests (mirroring the sources), recorded-frame data tests, tools, the
# kernel rig and benchmarks. Every folder below with a CMakeLists.txt is added.
find_package(GTest 1.12 REQUIRED)
# The tests compare the product's image loading with OpenCV's and write frames with it.
find_package(OpenCV 4.6 REQUIRED COMPONENTS imgcodecs)
include(GoogleTest)

set(RANGEFINDER_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# rangefinder_add_gtest(<name> SOURCES ... [LIBS ...] [LABELS ...])
# One GoogleTest binary; every TEST in it becomes a ctest entry carrying LABELS (default unit).
function(rangefinder_add_gtest name)
    cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT arg_LABELS)
        set(arg_LABELS unit)
    endif()
    add_executable(${name} ${arg_SOURCES})
    target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        RANGEFINDER_TEST_DATA_DIR="${RANGEFINDER_TEST_DATA_DIR}"
        RANGEFINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
        PROPERTIES LABELS "${arg_LABELS}")
endfunction()

add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_format.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS lint)
add_test(NAME spdx COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_spdx.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(spdx PROPERTIES LABELS lint)

file(GLOB_RECURSE test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file IN LISTS test_lists)
    get_filename_component(dir ${list_file} DIRECTORY)
    add_subdirectory(${dir})
endforeach()

# SPDX-License-Identifier: Apache-2.0
# Tests of the `rangefinder` command: in-process runs of every subcommand and bad input, and
# the real binary against the contract.
rangefinder_add_gtest(cli_test SOURCES cli_test.cpp history_command_test.cpp
    LIBS rangefinder_cli rangefinder_test_support rangefinder_test_images opencv_imgcodecs
         nlohmann_json::nlohmann_json rangefinder_history rangefinder_version)

add_test(NAME cli_binary_solve_contract
         COMMAND rangefinder solve --area 13466.3 --json)
rangefinder_unit_needs(rangefinder rangefinderd)
set_tests_properties(cli_binary_solve_contract PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION [[^\{"area":13466\.3,"distance_cm":32\.58[0-9]*,"status":"ok"\}]])
add_test(NAME cli_binary_out_of_range_exits_1
         COMMAND sh -c "$<TARGET_FILE:rangefinder> solve --area 29167.1 --json; test $? -eq 1")
set_tests_properties(cli_binary_out_of_range_exits_1 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION [["distance_cm":21\.91[0-9]*,"status":"out_of_range"]])
rangefinder_add_gtest(list_cameras_command_test SOURCES list_cameras_command_test.cpp
    LIBS rangefinder_cli nlohmann_json::nlohmann_json)
rangefinder_add_gtest(record_command_test SOURCES record_command_test.cpp
    LIBS rangefinder_cli rangefinder_test_support nlohmann_json::nlohmann_json)
rangefinder_add_gtest(calibrate_command_test SOURCES calibrate_command_test.cpp
    LIBS rangefinder_cli rangefinder_test_support opencv_imgcodecs nlohmann_json::nlohmann_json)

# Issue 12, deliverable 6: no shipped program loads OpenCV's imgcodecs (nor videoio, highgui).
# (Not in a cross build: the host's ldd cannot load the other architecture's programs, whose
# link lines are the same.)
if(NOT CMAKE_CROSSCOMPILING)
    add_test(NAME shipped_programs_load_no_imgcodecs
             COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/runtime_footprint.sh --check
                     $<TARGET_FILE:rangefinder> $<TARGET_FILE:rangefinderd>)
    set_tests_properties(shipped_programs_load_no_imgcodecs PROPERTIES LABELS unit)
endif()

# SPDX-License-Identifier: Apache-2.0
# Tests of the `rangefinder` command: in-process runs of every subcommand and bad input, and
# the real binary against the contract.
rangefinder_add_gtest(cli_test SOURCES cli_test.cpp history_command_test.cpp
    LIBS rangefinder_cli rangefinder_test_support rangefinder_test_images opencv_imgcodecs
         nlohmann_json::nlohmann_json rangefinder_history rangefinder_version)

# The real binary against the contract: the JSON line on stdout and the exit code (0 ok, 1 a
# measurement that is not ok).
set(rangefinder_binary ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:rangefinder>)
add_test(NAME cli_binary_solve_contract
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 0
                 --output [[^\{"area":13466\.3,"distance_cm":32\.58[0-9]*,"status":"ok"\}$]]
                 -- ${rangefinder_binary} solve --area 13466.3 --json)
rangefinder_unit_needs(rangefinder rangefinderd)
add_test(NAME cli_binary_out_of_range_exits_1
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 1
                 --output [[^\{"area":29167\.1,"distance_cm":21\.91[0-9]*,"status":"out_of_range"\}$]]
                 -- ${rangefinder_binary} solve --area 29167.1 --json)
set_tests_properties(cli_binary_solve_contract cli_binary_out_of_range_exits_1 PROPERTIES
    LABELS unit)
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

# SPDX-License-Identifier: Apache-2.0
# The test tree: unit tests (mirroring the sources), recorded-frame data tests, tools, the
# kernel rig and benchmarks. Every folder below with a CMakeLists.txt is added.
find_package(GTest 1.12 REQUIRED)
# The tests compare the product's image loading with OpenCV's and write frames with it.
find_package(OpenCV 4.6 REQUIRED COMPONENTS imgcodecs)
include(GoogleTest)

set(RANGEFINDER_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
# A test that checks a program's output checks its exit status too: `COMMAND
# ${RANGEFINDER_EXPECT_RUN} --status N --output REGEX -- PROGRAM...` (tools/expect_run.sh), never
# PASS_REGULAR_EXPRESSION alone, which ignores the status. A cross build puts
# ${CMAKE_CROSSCOMPILING_EMULATOR} before PROGRAM: ctest adds it only to a target's own command.
set(RANGEFINDER_EXPECT_RUN ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_run.sh)

# The tests see the whole tests/ tree (`#include "tests/unit/support/synth.h"`), and the
# product's headers only through the libraries they link, as the product does.
add_library(rangefinder_test_tree INTERFACE)
rangefinder_expose(rangefinder_test_tree FOLDER tests)
link_libraries(rangefinder_test_tree) # every target below

# The unit tests whose units run threads are labelled `unit_threads` (one label: the discovered
# tests cannot carry a list of them). `ctest -L unit` runs them with the others, `-L threads`
# only them; the test command builds just this target with ThreadSanitizer.
add_custom_target(rangefinder_threaded_tests)
# Every program a `unit`-labelled test runs: the sanitizer build of the test command builds this
# target alone, not the data, system and benchmark tools (rangefinder_unit_needs below adds the
# programs of the unit tests that are not GoogleTest binaries).
add_custom_target(rangefinder_unit_tests)
function(rangefinder_unit_needs)
    add_dependencies(rangefinder_unit_tests ${ARGN})
endfunction()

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
    if(arg_LABELS STREQUAL "unit_threads")
        add_dependencies(rangefinder_threaded_tests ${name})
    endif()
    if(arg_LABELS MATCHES "(^|;)unit(_threads)?(;|$)")
        rangefinder_unit_needs(${name})
    endif()
endfunction()

# rangefinder_add_lint(<name> <script in tools/>): a check of the whole source tree, label lint.
function(rangefinder_add_lint name script)
    add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/${script}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES LABELS lint)
endfunction()
rangefinder_add_lint(format check_format.sh)
rangefinder_add_lint(spdx check_spdx.sh)
rangefinder_add_lint(shellcheck check_shell.sh)
rangefinder_add_lint(self_contained check_self_contained.sh)
# The layers: every #include and link against docs/architecture.md's tables, and the check's
# own test on a fixture that crosses its table.
# (A packager's build that runs only the unit tests needs no Python: without it these two are
# left out; the test command installs it.)
find_package(Python3 3.9 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME layers
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.py
                     --root ${PROJECT_SOURCE_DIR} --links ${PROJECT_BINARY_DIR}/layer_links.txt)
    add_test(NAME layers_check_finds_crossings
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.sh ${Python3_EXECUTABLE})
    set_tests_properties(layers layers_check_finds_crossings PROPERTIES LABELS lint)
else()
    message(STATUS "rangefinder: no python3, so no layer check in ctest -L lint")
endif()
# clang-tidy (.clang-tidy) over the product's sources in this build's compile database, each
# file re-checked only when it, its headers, its flags or the checks changed (cached outside the
# build). Only with -DRANGEFINDER_TIDY=ON: a user's build and its ctest never run clang-tidy.
# It uses two cores; a cold run is long (several seconds of CPU a file), a warm one seconds.
option(RANGEFINDER_TIDY "ctest -L lint runs clang-tidy (tests/tools/check_tidy.py)" OFF)
if(RANGEFINDER_TIDY)
    find_program(RANGEFINDER_CLANG_TIDY clang-tidy)
    if(NOT Python3_Interpreter_FOUND OR NOT RANGEFINDER_CLANG_TIDY)
        message(FATAL_ERROR "RANGEFINDER_TIDY needs clang-tidy and python3 (install_deps.sh --tests)")
    endif()
    add_test(NAME tidy
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_tidy.py
                     --build ${PROJECT_BINARY_DIR} --jobs 2)
    set_tests_properties(tidy PROPERTIES LABELS lint PROCESSORS 2 TIMEOUT 3600)
endif()
# The committed diagrams are what Graphviz draws of their .dot files.
rangefinder_add_lint(diagrams check_diagrams.sh)

# A packager's build runs the unit label only (debian/rules): with RANGEFINDER_UNIT_TESTS_ONLY
# the folders that hold no unit test are left out (the data gates and the renderer they use,
# the MQTT scenarios, the benchmarks), a tenth of the build.
option(RANGEFINDER_UNIT_TESTS_ONLY "Build only the tests of ctest's unit label (and the rig's tools)" OFF)
set(non_unit_dirs data mqtt tools/render_stereo)
file(GLOB_RECURSE test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file IN LISTS test_lists)
    get_filename_component(dir ${list_file} DIRECTORY)
    string(FIND "${dir}/" "${CMAKE_CURRENT_SOURCE_DIR}/bench/" in_bench)
    if(NOT RANGEFINDER_BENCHMARKS AND in_bench EQUAL 0)
        continue()
    endif()
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
    if(RANGEFINDER_UNIT_TESTS_ONLY AND rel IN_LIST non_unit_dirs)
        continue()
    endif()
    add_subdirectory(${dir})
endforeach()

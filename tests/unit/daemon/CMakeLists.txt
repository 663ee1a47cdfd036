# SPDX-License-Identifier: Apache-2.0
# Tests of the daemon: its adapters in-process, and the real rangefinderd as a process
# (settings errors, sd_notify, the control socket, the history, the demo).
rangefinder_add_gtest(daemon_parts_test SOURCES history_store_test.cpp lcd_screen_test.cpp
                      event_loop_test.cpp camera_worker_test.cpp reading_report_test.cpp
    LIBS rangefinder_daemon rangefinder_test_support)
if(CMAKE_CROSSCOMPILING) # run under CMAKE_CROSSCOMPILING_EMULATOR (qemu-user)
    target_compile_definitions(daemon_parts_test PRIVATE RANGEFINDER_EMULATED)
endif()
# rangefinderd's capture thread (CameraWorker) and its event loop run in these processes.
rangefinder_add_gtest(daemon_process_test SOURCES daemon_process_test.cpp
    LIBS rangefinder_gpio rangefinder_history rangefinder_test_support LABELS unit_threads)
target_compile_definitions(daemon_process_test PRIVATE
    RANGEFINDERD="$<TARGET_FILE:rangefinderd>")
add_dependencies(daemon_process_test rangefinderd)

# The kill -9 loop against the daemon itself: a press every 30 ms, killed at random moments.
# kill_loop exits 0 only when all 30 kills landed on a running daemon, it committed readings,
# none was lost and every integrity_check was ok; its summary line must say so too.
add_test(NAME daemon_kill_loop
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 0
                 --output [[^kill_loop: kills=30 committed=[1-9][0-9]* found=[0-9]+ lost=0 rows=[0-9]+ integrity_failures=0 ]]
                 -- ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:kill_loop>
                 --fresh --db ${CMAKE_CURRENT_BINARY_DIR}/kill/history.db --kills 30
                 --min-ms 0 --max-ms 600 --
                 $<TARGET_FILE:rangefinderd> --demo ${RANGEFINDER_TEST_DATA_DIR}/sample
                 --state-dir ${CMAKE_CURRENT_BINARY_DIR}/kill --soak-ms 30)
set_tests_properties(daemon_kill_loop PROPERTIES LABELS "durability" TIMEOUT 300)

# The README's demo (`rangefinderd --demo tests/data/demo`: exp2's 35 cm pairs replayed) without
# a terminal presses once, prints the result screen and exits 0. The reading must be ok and
# within the README's accuracy figure for exp2 (max 1.11 %: 34.61-35.39 cm; the LCD rounds to
# 34.6-35.4), over the thesis' ten pairs. The patient press settings let qemu-user (the arm64
# package's tests, about a pair a second) take its ten pairs too.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/demo/patient.toml
     "[measure]\nring_max_age_ms = 60000\ntimeout_ms = 60000\n")
add_test(NAME daemon_demo_reads_35_cm_within_the_readme_figure
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 0
                 --output [[Appliance: reading ok (34\.(6[1-9]|[7-9][0-9])|35\.([0-2][0-9]|3[0-9])) cm .* n=10/10 ]]
                 --output [[^\|(34\.[6-9]|35\.[0-4]) cm +✓\|$]]
                 --output [[^\|±[0-9]+\.[0-9]+ +n=10\|$]]
                 -- ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:rangefinderd>
                 --demo ${RANGEFINDER_TEST_DATA_DIR}/demo --state-dir ${CMAKE_CURRENT_BINARY_DIR}/demo
                 --config ${CMAKE_CURRENT_BINARY_DIR}/demo/patient.toml)
set_tests_properties(daemon_demo_reads_35_cm_within_the_readme_figure PROPERTIES LABELS unit
                     TIMEOUT 120)

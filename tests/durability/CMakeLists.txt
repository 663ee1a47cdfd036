# SPDX-License-Identifier: Apache-2.0
# Durability: the kill -9 loop. `kill_loop` kills a history writer at random moments and checks
# that every id it reported committed survives with integrity_check ok; reusable against the
# daemon (`kill_loop --db DB -- rangefinderd ...` once it reports ids on $RANGEFINDER_COMMITTED_FD).
find_package(CLI11 REQUIRED)

add_library(rangefinder_kill_loop kill_loop.cpp)
target_link_libraries(rangefinder_kill_loop PUBLIC rangefinder_history)

add_executable(kill_loop kill_loop_main.cpp)
target_link_libraries(kill_loop PRIVATE rangefinder_kill_loop CLI11::CLI11)

add_executable(history_append_loop history_append_loop.cpp)
target_link_libraries(history_append_loop PRIVATE rangefinder_history)
rangefinder_unit_needs(kill_loop history_append_loop)

# 40 kills after 0-200 ms each: about 5 s. The seed is new each run and printed.
set(kill_db ${CMAKE_CURRENT_BINARY_DIR}/kill_loop.db)
add_test(NAME history_kill_loop_loses_no_committed_reading
         COMMAND kill_loop --fresh --db ${kill_db} --kills 40 --min-ms 0 --max-ms 200
                 -- $<TARGET_FILE:history_append_loop> --db ${kill_db})
set_tests_properties(history_kill_loop_loses_no_committed_reading PROPERTIES
    LABELS "unit;durability")

# The negative control: a writer that reports ids before committing them must be caught, and
# the loss must be the only fault (kill_loop's exit status 3), not a writer that never ran.
set(lying_db ${CMAKE_CURRENT_BINARY_DIR}/kill_loop_lying.db)
add_test(NAME history_kill_loop_catches_a_writer_that_reports_too_early
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 3
                 --output [[^kill_loop: kills=15 committed=[1-9][0-9]* found=[0-9]+ lost=[1-9][0-9]* .*integrity_failures=0 ]]
                 -- ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:kill_loop>
                 --fresh --db ${lying_db} --kills 15 --min-ms 50 --max-ms 200 --seed 7
                 -- $<TARGET_FILE:history_append_loop> --db ${lying_db} --report-before-commit)
set_tests_properties(history_kill_loop_catches_a_writer_that_reports_too_early PROPERTIES
    LABELS "unit;durability")

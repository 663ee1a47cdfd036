# SPDX-License-Identifier: Apache-2.0
# The libFuzzer harnesses: fuzzers in the clang build (RANGEFINDER_FUZZ), corpus replays elsewhere.
# Each harness is <name>_fuzzer.cpp and its corpus corpus/<name>/ (the seeds and every input that
# once crashed). With RANGEFINDER_FUZZ it links libFuzzer's main (run_fuzzers.sh runs it); in any
# other build it links replay_main.cpp and ctest replays its corpus (label unit), so the harnesses
# compile with gcc -Werror and the old crashes stay fixed under the ASan build too.
set(settings_libs rangefinder_config rangefinder_log)
set(profile_libs rangefinder_config rangefinder_ranging rangefinder_log)
set(manifest_libs rangefinder_camera)
set(image_libs rangefinder_camera rangefinder_log)
set(mjpeg_libs rangefinder_camera)
set(control_socket_libs rangefinder_gpio rangefinder_log)
set(history_time_libs rangefinder_history)

add_custom_target(rangefinder_fuzzers)
foreach(harness settings profile manifest image mjpeg control_socket history_time)
    if(RANGEFINDER_FUZZ)
        add_executable(fuzz_${harness} ${harness}_fuzzer.cpp)
        target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
        target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(fuzz_${harness} ${harness}_fuzzer.cpp replay_main.cpp)
        add_test(NAME fuzz_corpus_${harness}
                 COMMAND fuzz_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
        set_tests_properties(fuzz_corpus_${harness} PROPERTIES LABELS unit)
        rangefinder_unit_needs(fuzz_${harness})
    endif()
    target_link_libraries(fuzz_${harness} PRIVATE ${${harness}_libs})
    add_dependencies(rangefinder_fuzzers fuzz_${harness})
endforeach()

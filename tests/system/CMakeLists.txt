# SPDX-License-Identifier: Apache-2.0
# The kernel rig (ctest label `system`): its tools, and rig.sh booting the Debian kernel in
# QEMU with vivid, gpio-sim and i2c-stub to run every scenario in scenarios/.
find_package(tl-expected REQUIRED)

add_library(rig_v4l2 STATIC tools/v4l2_node.cpp)
target_link_libraries(rig_v4l2 PUBLIC rangefinder_sys tl::expected)

# The feeder links no OpenCV (it starts in a fraction of a second in the guest); the
# converter does the image decoding, on the host before the boot where it can.
add_executable(rig_frame_feeder tools/frame_feeder.cpp)
target_link_libraries(rig_frame_feeder PRIVATE rig_v4l2 CLI11::CLI11)

add_executable(rig_frame_convert tools/frame_convert.cpp)
target_link_libraries(rig_frame_convert PRIVATE rangefinder_camera CLI11::CLI11)

add_executable(rig_frame_grab tools/frame_grab.cpp)
target_link_libraries(rig_frame_grab PRIVATE rig_v4l2 CLI11::CLI11)

add_executable(rig_i2c_send tools/i2c_send.cpp)
target_link_libraries(rig_i2c_send PRIVATE rangefinder_sys CLI11::CLI11)

add_executable(rig_notify_sink tools/notify_sink.cpp)
target_link_libraries(rig_notify_sink PRIVATE CLI11::CLI11)

add_executable(rig_make_frames tools/make_frames.cpp)
target_link_libraries(rig_make_frames PRIVATE opencv_core opencv_imgcodecs CLI11::CLI11)

# The cached artefacts first (the first run builds gpio-sim: 30-80 s here, unpacking
# linux-source), so the rig's own 5 minutes are the boot and the scenarios. One QEMU boot runs
# every scenario; rig.sh keeps within --budget, so a hung guest is ended, and reported,
# before ctest's timeout.
add_test(NAME system_rig_artefacts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rig.sh --build-dir ${PROJECT_BINARY_DIR} --prepare)
set_tests_properties(system_rig_artefacts PROPERTIES LABELS system TIMEOUT 300 RUN_SERIAL TRUE
                     FIXTURES_SETUP rig_artefacts)
add_test(NAME system_rig
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rig.sh --build-dir ${PROJECT_BINARY_DIR}
                 --budget 290)
set_tests_properties(system_rig PROPERTIES LABELS system TIMEOUT 300 RUN_SERIAL TRUE
                     FIXTURES_REQUIRED rig_artefacts)

# The rig from a build folder under /tmp, where the guest mounts a tmpfs (tmp_build.sh: the
# tools copied there, two self-checks, one boot of about 30 s).
add_test(NAME system_rig_tmp_build
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tmp_build.sh --build-dir ${PROJECT_BINARY_DIR}
                 --budget 110)
set_tests_properties(system_rig_tmp_build PROPERTIES LABELS system TIMEOUT 120 RUN_SERIAL TRUE
                     FIXTURES_REQUIRED rig_artefacts)

# The power cut (power_cut.sh): rangefinderd soaking on an ext4 image, QEMU killed with SIGKILL
# at a random moment after 4 boots' first commits, every committed id checked at the next boot
# (about 110 s). Its negative control runs the daemon under eatmydata (no fsync): one cut must
# lose committed readings, or the test could not tell.
add_test(NAME system_power_cut
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/power_cut.sh --build-dir ${PROJECT_BINARY_DIR}
                 --cycles 4 --budget 240)
set_tests_properties(system_power_cut PROPERTIES LABELS "system;durability" TIMEOUT 300
                     RUN_SERIAL TRUE FIXTURES_REQUIRED rig_artefacts)
# Its exit status is 1 for the loss; no "FAIL" line may say it failed for another reason (no
# commit, no check after the cut), and its summary must count commits and the loss.
add_test(NAME system_power_cut_catches_unsynced_commits
         COMMAND ${RANGEFINDER_EXPECT_RUN} --status 1
                 --output [[^power-cut: cycles=1 committed=[1-9][0-9]* found=[0-9]+ lost=[1-9][0-9]* ]]
                 --reject [[^power-cut: FAIL]]
                 -- ${CMAKE_CURRENT_SOURCE_DIR}/power_cut.sh --build-dir ${PROJECT_BINARY_DIR}
                 --cycles 1 --no-fsync --budget 120)
set_tests_properties(system_power_cut_catches_unsynced_commits PROPERTIES
    LABELS "system;durability" TIMEOUT 150 RUN_SERIAL TRUE FIXTURES_REQUIRED rig_artefacts)

# The arm64 guest (arm64/boot.sh, label system_arm64): Debian 12 arm64 booted with systemd
# under TCG installs the arm64 package (tests/packaging's fixture deb_arm64, in deb/) and runs
# its scenarios. The artefacts first (kernel, modules, initrd and image, cached under
# /var/cache/rangefinder-ci: a fresh image is about 10 minutes), then one boot within --budget.
set(arm64_boot ${CMAKE_CURRENT_SOURCE_DIR}/arm64/boot.sh --deb ${PROJECT_BINARY_DIR}/deb
               --build-dir ${PROJECT_BINARY_DIR})
add_test(NAME system_arm64_artefacts COMMAND ${arm64_boot} --prepare)
set_tests_properties(system_arm64_artefacts PROPERTIES LABELS system_arm64 TIMEOUT 1800
                     RUN_SERIAL TRUE FIXTURES_SETUP arm64_artefacts FIXTURES_REQUIRED deb_arm64)
add_test(NAME system_arm64 COMMAND ${arm64_boot} --budget 960)
set_tests_properties(system_arm64 PROPERTIES LABELS system_arm64 TIMEOUT 990 RUN_SERIAL TRUE
                     FIXTURES_REQUIRED "deb_arm64;arm64_artefacts")
